// The table the dispatcher finds a call's registration in, by hook site:
// open addressing, read by the dispatcher on any thread without a lock
// while the session's own thread inserts (see Session::Table in session.h).
#include <atomic>
#include <cstdint>
#include <memory>

#include "MockItNow/internal/core.h"

namespace MockItNow {
namespace internal {

namespace {

std::size_t Hash(const void* p, std::size_t mask) {
  auto v = reinterpret_cast<std::uintptr_t>(p);
  v ^= v >> 17;
  v *= static_cast<std::uintptr_t>(0x9E3779B97F4A7C15ull);
  return (v >> 7) & mask;
}

}  // namespace

void Session::Insert(const void* key, Registration* reg) {
  // Puts k -> r in the first free slot of its probe sequence; the value is
  // stored before the key, so a reader that sees the key sees its value.
  auto place = [](Table* t, const void* k, Registration* r) {
    for (std::size_t i = Hash(k, t->mask);; i = (i + 1) & t->mask) {
      if (!t->slots[i].key.load(std::memory_order_relaxed)) {
        t->slots[i].reg.store(r, std::memory_order_relaxed);
        t->slots[i].key.store(k, std::memory_order_release);
        ++t->used;
        return;
      }
    }
  };
  Table* t = table_.load(std::memory_order_relaxed);
  if ((t->used + 1) * 2 > t->mask + 1) {
    // Grow into a new table, published whole; readers of the old one still
    // find every key it had, and it is freed with the session.
    auto grown = std::make_unique<Table>((t->mask + 1) * 2);
    for (std::size_t i = 0; i <= t->mask; ++i)
      if (const void* k = t->slots[i].key.load(std::memory_order_relaxed))
        place(grown.get(), k, t->slots[i].reg.load(std::memory_order_relaxed));
    t = grown.get();
    tables_.push_back(std::move(grown));
    table_.store(t, std::memory_order_release);
  }
  place(t, key, reg);
}

Registration* Session::Lookup(const void* site) const {
  const Table* t = table_.load(std::memory_order_acquire);
  for (std::size_t i = Hash(site, t->mask);; i = (i + 1) & t->mask) {
    const void* k = t->slots[i].key.load(std::memory_order_acquire);
    if (k == site) return t->slots[i].reg.load(std::memory_order_relaxed);
    if (!k) return nullptr;
  }
}

}  // namespace internal
}  // namespace MockItNow
