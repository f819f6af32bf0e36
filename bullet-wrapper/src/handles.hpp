// handles.hpp -- opaque handles: typed, generation-checked slots that refuse stale handles.
#ifndef CXB_HANDLES_HPP
#define CXB_HANDLES_HPP

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "cram_xform_bullet.h"

namespace cxb {

// Each kind of object has its own table; the kind is part of the handle, so a
// body handle passed where a world is expected is refused.
enum class HandleKind : uint8_t {
  world = 1,
  shape = 2,
  body = 3,
  renderer = 4,
  urdf_model = 5,
  kinematic_model = 6,
  mesh = 7,
};

// Objects alive over all tables, for the leak tests.
extern std::atomic<int64_t> live_object_count;

// A handle is kind (8 bits) | generation (24 bits) | slot index (32 bits).
// Generations start at 1, so no valid handle is 0.
template <typename T>
class HandleTable {
 public:
  explicit HandleTable(HandleKind kind) : kind_(kind) {}

  // Tables are globals that live until the process exits.  The objects still in
  // one then are left to the operating system: destroying them from a static
  // destructor, after libraries such as Mesa have torn themselves down, crashes.
  ~HandleTable() {
    for (Slot &slot : slots_) static_cast<void>(slot.object.release());
  }

  HandleTable(const HandleTable &) = delete;
  HandleTable &operator=(const HandleTable &) = delete;

  cxb_handle insert(std::unique_ptr<T> object) {
    std::lock_guard<std::mutex> lock(mutex_);
    uint32_t index;
    if (!free_.empty()) {
      index = free_.back();
      free_.pop_back();
    } else {
      index = static_cast<uint32_t>(slots_.size());
      slots_.push_back(Slot{});
    }
    Slot &slot = slots_[index];
    slot.generation = (slot.generation % 0xFFFFFFu) + 1u;
    slot.object = std::move(object);
    ++live_object_count;
    return encode(index, slot.generation);
  }

  // The object HANDLE names, or nullptr when the handle is invalid or stale.
  T *find(cxb_handle handle) const {
    uint32_t index, generation;
    if (!decode(handle, &index, &generation)) return nullptr;
    std::lock_guard<std::mutex> lock(mutex_);
    if (index >= slots_.size()) return nullptr;
    const Slot &slot = slots_[index];
    if (slot.generation != generation || !slot.object) return nullptr;
    return slot.object.get();
  }

  // Removes and returns the object, or nullptr when the handle is invalid.
  std::unique_ptr<T> take(cxb_handle handle) {
    uint32_t index, generation;
    if (!decode(handle, &index, &generation)) return nullptr;
    std::lock_guard<std::mutex> lock(mutex_);
    if (index >= slots_.size()) return nullptr;
    Slot &slot = slots_[index];
    if (slot.generation != generation || !slot.object) return nullptr;
    std::unique_ptr<T> object = std::move(slot.object);
    free_.push_back(index);
    --live_object_count;
    return object;
  }

 private:
  struct Slot {
    uint32_t generation = 0;
    std::unique_ptr<T> object;
  };

  cxb_handle encode(uint32_t index, uint32_t generation) const {
    return (static_cast<uint64_t>(kind_) << 56) |
           (static_cast<uint64_t>(generation & 0xFFFFFFu) << 32) | index;
  }

  bool decode(cxb_handle handle, uint32_t *index, uint32_t *generation) const {
    if ((handle >> 56) != static_cast<uint64_t>(kind_)) return false;
    *generation = static_cast<uint32_t>((handle >> 32) & 0xFFFFFFu);
    *index = static_cast<uint32_t>(handle & 0xFFFFFFFFu);
    return *generation != 0;
  }

  HandleKind kind_;
  mutable std::mutex mutex_;
  std::vector<Slot> slots_;
  std::vector<uint32_t> free_;
};

}  // namespace cxb

#endif  // CXB_HANDLES_HPP
