// Reads the compile units' ranges and names from a PE image's DWARF: only
// each unit's first DIE (DW_TAG_compile_unit), so a small reader of the
// unit headers and abbreviation tables is enough; DWARF 2 to 5, 32-bit
// format. The image is the file on disk: debug sections are not loaded.
#include "platform/objfmt/pe/dwarf-units-pe.h"

#include <windows.h>

#include <cstring>
#include <map>

namespace MockItNow {
namespace internal {
namespace {

// A bounds-checked cursor over one section's bytes.
struct Cursor {
  const unsigned char* p;
  const unsigned char* end;
  bool ok = true;

  bool Need(std::size_t n) {
    if (static_cast<std::size_t>(end - p) < n) ok = false;
    return ok;
  }
  std::uint64_t Fixed(std::size_t n) {  // little-endian, n <= 8
    if (!Need(n)) return 0;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
    p += n;
    return v;
  }
  std::uint64_t Uleb() {
    std::uint64_t v = 0;
    for (unsigned shift = 0; Need(1); shift += 7) {
      const unsigned char b = *p++;
      if (shift < 64) v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) break;
    }
    return v;
  }
  std::int64_t Sleb() {
    std::int64_t v = 0;
    unsigned shift = 0;
    unsigned char b = 0x80;
    while ((b & 0x80) && Need(1)) {
      b = *p++;
      if (shift < 64) v |= static_cast<std::int64_t>(b & 0x7f) << shift;
      shift += 7;
    }
    if (shift < 64 && (b & 0x40)) v |= -(static_cast<std::int64_t>(1) << shift);
    return v;
  }
  void Skip(std::uint64_t n) {
    if (Need(static_cast<std::size_t>(n))) p += n;
  }
  std::string CString() {
    const void* nul = ok ? std::memchr(p, 0, static_cast<std::size_t>(end - p)) : nullptr;
    if (!nul) {
      ok = false;
      return {};
    }
    std::string s(reinterpret_cast<const char*>(p));
    p = static_cast<const unsigned char*>(nul) + 1;
    return s;
  }
};

struct Section {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
};

// The debug sections, by name; long names ("/4") are in the COFF string table.
std::map<std::string, Section> DebugSections(const std::vector<char>& f,
                                             const std::vector<IMAGE_SECTION_HEADER>& sections,
                                             std::size_t strtab) {
  std::map<std::string, Section> out;
  for (const IMAGE_SECTION_HEADER& s : sections) {
    std::string name(reinterpret_cast<const char*>(s.Name), strnlen(reinterpret_cast<const char*>(s.Name), 8));
    if (!name.empty() && name[0] == '/') {
      const std::size_t at = strtab + std::strtoul(name.c_str() + 1, nullptr, 10);
      if (at >= f.size()) continue;
      name.assign(f.data() + at, strnlen(f.data() + at, f.size() - at));
    }
    if (name.rfind(".debug_", 0) != 0) continue;
    const std::size_t size = s.Misc.VirtualSize && s.Misc.VirtualSize < s.SizeOfRawData
                                 ? s.Misc.VirtualSize
                                 : s.SizeOfRawData;
    if (s.PointerToRawData + size > f.size()) continue;
    out[name] = {reinterpret_cast<const unsigned char*>(f.data()) + s.PointerToRawData, size};
  }
  return out;
}

std::string StringAt(const Section& s, std::uint64_t at) {
  if (!s.data || at >= s.size) return {};
  const char* p = reinterpret_cast<const char*>(s.data) + at;
  return std::string(p, strnlen(p, s.size - static_cast<std::size_t>(at)));
}

// Reads one attribute value of form `form`: a number (constants, addresses,
// offsets) into *num, a string into *str; skips what is neither.
void ReadForm(Cursor& c, std::uint64_t form, std::uint8_t addr_size, std::uint16_t version,
              std::int64_t implicit, const std::map<std::string, Section>& secs,
              std::uint64_t* num, std::string* str, bool* is_addr) {
  *is_addr = false;
  auto sec = [&](const char* n) -> Section {
    auto it = secs.find(n);
    return it == secs.end() ? Section() : it->second;
  };
  switch (form) {
    case 0x01: *num = c.Fixed(addr_size); *is_addr = true; break;           // addr
    case 0x0b: case 0x11: case 0x0c: case 0x25: case 0x29:                 // data1 ref1 flag strx1 addrx1
      *num = c.Fixed(1); break;
    case 0x05: case 0x12: case 0x26: case 0x2a: *num = c.Fixed(2); break;   // data2 ref2 strx2 addrx2
    case 0x27: case 0x2b: *num = c.Fixed(3); break;                         // strx3 addrx3
    case 0x06: case 0x13: case 0x17: case 0x1c: case 0x28: case 0x2c:      // data4 ref4 sec_offset ref_sup4 strx4 addrx4
      *num = c.Fixed(4); break;
    case 0x07: case 0x14: case 0x20: *num = c.Fixed(8); break;              // data8 ref8 ref_sig8
    case 0x1e: c.Skip(16); break;                                          // data16
    case 0x0d: case 0x0f: case 0x15: case 0x1a: case 0x1b: case 0x22: case 0x23:  // LEB forms
      *num = c.Uleb(); break;
    case 0x10: *num = c.Fixed(version <= 2 ? addr_size : 4); break;         // ref_addr
    case 0x08: *str = c.CString(); break;                                   // string
    case 0x0e: *str = StringAt(sec(".debug_str"), c.Fixed(4)); break;       // strp
    case 0x1f: *str = StringAt(sec(".debug_line_str"), c.Fixed(4)); break;  // line_strp
    case 0x1d: c.Fixed(4); break;                                           // strp_sup
    case 0x0a: c.Skip(c.Fixed(1)); break;                                   // block1
    case 0x03: c.Skip(c.Fixed(2)); break;                                   // block2
    case 0x04: c.Skip(c.Fixed(4)); break;                                   // block4
    case 0x09: case 0x18: c.Skip(c.Uleb()); break;                          // block exprloc
    case 0x19: *num = 1; break;                                             // flag_present
    case 0x21: *num = static_cast<std::uint64_t>(implicit); break;          // implicit_const
    case 0x16:                                                              // indirect
      ReadForm(c, c.Uleb(), addr_size, version, 0, secs, num, str, is_addr);
      break;
    default: c.ok = false; break;  // unknown: the rest of the unit cannot be read
  }
}

}  // namespace

std::vector<DwarfUnit> ReadDwarfUnits(const std::vector<char>& image,
                                      const std::vector<IMAGE_SECTION_HEADER>& sections,
                                      std::size_t strtab) {
  std::vector<DwarfUnit> out;
  const auto secs = DebugSections(image, sections, strtab);
  auto info_it = secs.find(".debug_info");
  auto abbrev_it = secs.find(".debug_abbrev");
  if (info_it == secs.end() || abbrev_it == secs.end()) return out;
  const Section info = info_it->second, abbrev = abbrev_it->second;
  Cursor units{info.data, info.data + info.size};
  while (units.ok && units.end - units.p >= 11) {
    const std::uint64_t length = units.Fixed(4);
    if (length >= 0xfffffff0u || length > static_cast<std::uint64_t>(units.end - units.p)) break;
    Cursor c{units.p, units.p + length};
    units.p += length;
    const auto version = static_cast<std::uint16_t>(c.Fixed(2));
    std::uint64_t abbrev_off;
    std::uint8_t addr_size;
    if (version >= 5) {
      const std::uint64_t unit_type = c.Fixed(1);
      addr_size = static_cast<std::uint8_t>(c.Fixed(1));
      abbrev_off = c.Fixed(4);
      if (unit_type != 1) continue;  // DW_UT_compile only
    } else {
      abbrev_off = c.Fixed(4);
      addr_size = static_cast<std::uint8_t>(c.Fixed(1));
    }
    const std::uint64_t code = c.Uleb();
    if (!c.ok || abbrev_off >= abbrev.size || version < 2 || version > 5) continue;
    // The abbreviation of the first DIE.
    Cursor a{abbrev.data + abbrev_off, abbrev.data + abbrev.size};
    bool found = false;
    while (a.ok && !found) {
      const std::uint64_t ac = a.Uleb();
      if (ac == 0) break;
      const std::uint64_t tag = a.Uleb();
      a.Fixed(1);  // has children
      if (ac == code) {
        found = tag == 0x11;  // DW_TAG_compile_unit
        break;
      }
      for (;;) {  // skip this abbreviation's attribute specs
        const std::uint64_t at = a.Uleb(), form = a.Uleb();
        if (form == 0x21) a.Sleb();
        if ((at == 0 && form == 0) || !a.ok) break;
      }
    }
    if (!found) continue;
    DwarfUnit u;
    std::uint64_t high = 0;
    bool have_low = false, have_high = false, high_is_addr = false;
    for (;;) {
      const std::uint64_t at = a.Uleb(), form = a.Uleb();
      const std::int64_t implicit = form == 0x21 ? a.Sleb() : 0;
      if ((at == 0 && form == 0) || !a.ok || !c.ok) break;
      std::uint64_t num = 0;
      std::string str;
      bool is_addr = false;
      ReadForm(c, form, addr_size, version, implicit, secs, &num, &str, &is_addr);
      if (at == 0x03) u.name = str;                                  // DW_AT_name
      if (at == 0x11 && is_addr) u.low = num, have_low = true;       // DW_AT_low_pc
      if (at == 0x12) high = num, have_high = true, high_is_addr = is_addr;  // DW_AT_high_pc
    }
    if (!c.ok || !have_low || !have_high || u.name.empty()) continue;
    u.high = high_is_addr ? high : u.low + high;  // DWARF 4+: an offset from low_pc
    if (u.high > u.low) out.push_back(std::move(u));
  }
  return out;
}

}  // namespace internal
}  // namespace MockItNow
