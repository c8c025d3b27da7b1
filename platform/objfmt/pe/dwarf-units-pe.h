// The compile units described by a PE image's DWARF (.debug_info): the
// address range and source file of each, for symbols-pe.cpp, which needs a
// function's file where the COFF `.file` record lost it (clang's names, cut
// to 14 characters by GNU ld).
#ifndef MOCKITNOW_PLATFORM_OBJFMT_PE_DWARF_UNITS_PE_H_
#define MOCKITNOW_PLATFORM_OBJFMT_PE_DWARF_UNITS_PE_H_

#include <windows.h>

#include <cstdint>
#include <string>
#include <vector>

namespace MockItNow {
namespace internal {

struct DwarfUnit {
  std::uint64_t low = 0, high = 0;  // [low, high): link-time addresses (ImageBase + RVA)
  std::string name;                 // DW_AT_name: the file as given to the compiler
};

// The units of `image` (the whole file, with its section headers and the
// offset of its COFF string table, where long section names are) that give
// one contiguous range (DW_AT_low_pc and DW_AT_high_pc; a unit described by
// DW_AT_ranges is left out). Empty if it has no .debug_info (built without
// -g, or stripped).
std::vector<DwarfUnit> ReadDwarfUnits(const std::vector<char>& image,
                                      const std::vector<IMAGE_SECTION_HEADER>& sections,
                                      std::size_t strtab);

}  // namespace internal
}  // namespace MockItNow

#endif  // MOCKITNOW_PLATFORM_OBJFMT_PE_DWARF_UNITS_PE_H_
