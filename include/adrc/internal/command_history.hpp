// adrc/internal/command_history.hpp: the commands a delay-aware observer
// has sent to a plant with dead time, in a ring of fixed capacity (no
// allocation, no division: the index wraps by a compare, which the
// Cortex-M0+ does in two instructions).
//
// CommandRing<V, C> holds the last C + 1 model inputs c(k - C) .. c(k),
// so that after push(c(k)) the command of d ticks ago, c(k - d), is readable
// for any d <= C (an apply() to another d loses nothing); CommandHistory
// adds the d in force. CommandHistory<V, 0> is an empty type: a controller
// without delay compensation uses it as an empty base and pays no byte and
// no instruction.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace adrc::internal {

/// The largest capacity of a command history (its indexes are 16-bit).
inline constexpr std::size_t kMaxDelayCapacity = 4096;

/// The ring alone: c(k - d) for a d the caller holds (the Q15 ADRC reads
/// its d from the set's formats, an immediate in a compile-time controller).
template <typename V, std::size_t Capacity>
class CommandRing {
  static_assert(Capacity <= kMaxDelayCapacity, "delay capacity above 4096 samples");

 public:
  /// c(k) becomes the newest entry; c(k - Capacity - 1) is dropped.
  constexpr void push(V c) {
    head_ = head_ == Capacity ? 0 : static_cast<std::uint16_t>(head_ + 1);
    slot_[head_] = c;
  }
  /// c(k - d), d <= Capacity.
  [[nodiscard]] constexpr V back(std::size_t d) const { return slot_[index_back(d)]; }
  /// c(k): set_applied_command() corrects it when a clamp outside changed it.
  [[nodiscard]] constexpr V& newest() { return slot_[head_]; }
  [[nodiscard]] constexpr V newest() const { return slot_[head_]; }
  /// Every entry c (a plant at rest under c): O(Capacity).
  constexpr void fill(V c) {
    for (V& s : slot_) s = c;
  }
  /// Every entry through f (apply(): a change of the command's format), O(Capacity).
  template <typename F>
  constexpr void map(F f) {
    for (V& s : slot_) s = f(s);
  }

 private:
  [[nodiscard]] constexpr std::size_t index_back(std::size_t d) const {
    return head_ >= d ? head_ - d : head_ + Capacity + 1 - d;
  }
  std::array<V, Capacity + 1> slot_{};
  std::uint16_t head_ = 0;  ///< the slot of c(k)
};

/// The ring and the d in force (the float ADRC's history).
template <typename V, std::size_t Capacity>
class CommandHistory : public CommandRing<V, Capacity> {
 public:
  /// c(k - d) for the d in force (d <= Capacity).
  [[nodiscard]] constexpr V delayed() const { return CommandRing<V, Capacity>::back(delay_); }
  [[nodiscard]] constexpr std::uint16_t delay() const { return delay_; }
  constexpr void set_delay(std::uint16_t d) { delay_ = d; }

 private:
  std::uint16_t delay_ = 0;  ///< d of the set in force
};

template <typename V>
class CommandHistory<V, 0> {
 public:
  [[nodiscard]] static constexpr std::uint16_t delay() { return 0; }
};

}  // namespace adrc::internal
