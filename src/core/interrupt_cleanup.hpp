#pragma once
// Files a command must not leave behind when it is interrupted, such as a video's partial file.
// Their writer keeps a CleanupOnInterrupt while the file exists; the pdw command's SIGINT/SIGTERM
// handler (io/interrupt_cleanup.cpp) removes every file still registered, then lets the signal end the
// process.  Nothing can clean up after SIGKILL.  The registry is a fixed set of slots guarded by
// atomics, so the handler can read it at any moment without locks or allocation.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstring>
#include <string_view>

namespace pdw {

namespace interrupt_cleanup_detail {
enum : int { free_slot, busy, ready };
struct Slot {
  std::atomic<int> state{free_slot};
  char path[4096] = {};
};
inline std::array<Slot, 32> slots;
}  // namespace interrupt_cleanup_detail

class CleanupOnInterrupt {
 public:
  // A path that does not fit, or a 33rd file at once, is simply not registered.
  explicit CleanupOnInterrupt(std::string_view path) {
    using namespace interrupt_cleanup_detail;
    if (path.size() >= sizeof(Slot::path)) return;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      int expected = free_slot;
      if (!slots[i].state.compare_exchange_strong(expected, busy)) continue;
      std::memcpy(slots[i].path, path.data(), path.size());
      slots[i].path[path.size()] = '\0';
      slots[i].state.store(ready);
      slot_ = static_cast<int>(i);
      return;
    }
  }
  ~CleanupOnInterrupt() {
    if (slot_ >= 0) interrupt_cleanup_detail::slots[static_cast<std::size_t>(slot_)].state.store(interrupt_cleanup_detail::free_slot);
  }
  CleanupOnInterrupt(const CleanupOnInterrupt&) = delete;
  CleanupOnInterrupt& operator=(const CleanupOnInterrupt&) = delete;

 private:
  int slot_ = -1;
};

// Calls `f` with each registered path.  Async-signal-safe (for a signal-safe `f`).
inline void for_each_file_to_clean(void (*f)(const char* path)) noexcept {
  for (auto& slot : interrupt_cleanup_detail::slots)
    if (slot.state.load() == interrupt_cleanup_detail::ready) f(slot.path);
}

}  // namespace pdw
