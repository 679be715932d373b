// pil/pil_firmware.cpp: the processor-in-the-loop image, one
// source for every board (docs/pil.md). It answers the host's frames
// (pil_protocol.hpp) on the board's log UART, polled, one frame in flight:
//
// - kHello: the image's library version, core, counter and board name.
// - kSet: a coefficient set's bytes behind a header naming the family,
//   order and arithmetic, the library version and sizeof the set. A set of
//   another version, of a controller the image does not have, or of another
//   size is refused with its SetResult; otherwise configure(set) installs it
//   and its Status is answered (kRefused with that Status, the controller in
//   force unchanged). The image never designs: it links no double
//   arithmetic (NO_SOFT_DOUBLE).
// - kStep: (r, y, optional u_ff, manual flag and command) -> one step() of
//   the installed controller, answered with u, the controller's flags and
//   the counter ticks of that step() call.
//
// The controllers: Adrc, Pidf and PidfExact in float, Q15Adrc, Q15Pidf and
// Q15PidfExact in both Q15 precisions, order 1 and 2 each (18 in all).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "adrc/adrc.hpp"
#include "adrc/board/core.hpp"
#include "adrc/board/uart.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_controllers.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc/version.h"
#include "board.hpp"
#include "adrc/board/free_counter.hpp"  // after board.hpp, whose clock it uses
#include "pil_protocol.hpp"

#ifndef ADRC_PIL_CORE
#error "ADRC_PIL_CORE (an adrc::pil::Core value) is defined by pil/CMakeLists.txt"
#endif

namespace pil = adrc::pil;

ADRC_BOARD_EMPTY_FUNCTION(adrc_pil_empty_step);
extern "C" void adrc_pil_empty_step(void*, const pil::StepRequest*, std::uint32_t*);

namespace {

// ---- The counter ---------------------------------------------------------
// DWT CYCCNT where the board has it running (the STM32F405; QEMU's DWT
// reads 0, so there too SysTick), SysTick running free at the core clock on
// the other Cortex-M boards, minstret on RISC-V.
struct StepCounter {
  bool dwt = false;
  void start() {
#if defined(ADRC_PIL_BOARD_DWT)
    dwt = adrc::board::cycle_counter_is_dwt();
#endif
    if (!dwt) adrc::board::free_counter::start();
  }
  [[nodiscard]] std::uint32_t read() const {
#if defined(__arm__)
    if (dwt) return adrc::board::cortex_m::reg(adrc::board::cortex_m::kDwtCyccnt);
#endif
    return adrc::board::free_counter::read();
  }
  [[nodiscard]] std::uint32_t elapsed(std::uint32_t first, std::uint32_t last) const {
    return dwt ? last - first : adrc::board::free_counter::elapsed(first, last);
  }
  [[nodiscard]] pil::Counter kind() const {
#if defined(__riscv)
    return pil::Counter::kMinstret;
#else
    return dwt ? pil::Counter::kDwtCycles : pil::Counter::kSysTick;
#endif
  }
  [[nodiscard]] static std::uint32_t hz() {
#if defined(__riscv)
    return 0;
#else
    return adrc::board::kCoreClockHz;
#endif
  }
};

StepCounter g_counter;
std::uint32_t g_overhead = 0;  // ticks of timing an empty call

// ---- Reports a controller may have (detected, so that a report added to a
// family later is wired without a change here) ------------------------------
template <typename C, typename = void>
struct HasFault : std::false_type {};
template <typename C>
struct HasFault<C, std::void_t<decltype(std::declval<const C&>().fault())>> : std::true_type {};
template <typename C, typename = void>
struct HasSaturated : std::false_type {};
template <typename C>
struct HasSaturated<C, std::void_t<decltype(std::declval<const C&>().saturated())>> : std::true_type {};
template <typename C, typename = void>
struct HasLimited : std::false_type {};
template <typename C>
struct HasLimited<C, std::void_t<decltype(std::declval<const C&>().limited())>> : std::true_type {};

template <typename C>
std::uint8_t flags_of(const C& c) {
  std::uint8_t f = 0;
  if constexpr (HasFault<C>::value) {
    if (c.fault()) f = static_cast<std::uint8_t>(f | pil::kFlagFault);
  }
  if constexpr (HasSaturated<C>::value) {
    if (c.saturated()) f = static_cast<std::uint8_t>(f | pil::kFlagSaturated);
  }
  if constexpr (HasLimited<C>::value) {
    if (c.limited()) f = static_cast<std::uint8_t>(f | pil::kFlagLimited);
  }
  if (c.mode() == adrc::Mode::kManual) f = static_cast<std::uint8_t>(f | pil::kFlagManual);
  return f;
}

// ---- One controller type -------------------------------------------------
float float_of(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
std::uint32_t bits_of(float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}
adrc::Q15 q15_of(std::uint32_t raw) { return adrc::Q15::from_raw(static_cast<std::int16_t>(raw & 0xFFFFU)); }
std::uint32_t raw_of(adrc::Q15 q) { return static_cast<std::uint32_t>(static_cast<std::int32_t>(q.raw())); }

template <typename C, bool kQ15>
struct Runner {
  using Set = adrc::Designed<typename C::Coefficients>;
  static_assert(std::is_trivially_copyable_v<Set>, "a set travels as its bytes");
  static inline C ctrl{};
  static inline std::uint32_t manual_bits = 0;

  static adrc::Status configure(const std::uint8_t* bytes) {
    Set set;
    std::memcpy(&set, bytes, sizeof set);
    const adrc::Status status = ctrl.configure(set);  // on an error nothing changes
    if (status == adrc::Status::kOk) manual_bits = 0;
    return status;
  }

  // The step() call alone, never inlined into the timing.
  [[gnu::noipa]] static void call_step(void*, const pil::StepRequest* q, std::uint32_t* u) {
    const bool ff = (q->flags & pil::kStepHasFeedForward) != 0U;
    if constexpr (kQ15) {
      const adrc::Q15 out = ff ? ctrl.step(q15_of(q->r), q15_of(q->y), q15_of(q->u_ff)) : ctrl.step(q15_of(q->r), q15_of(q->y));
      *u = raw_of(out);
    } else {
      const float out = ff ? ctrl.step(float_of(q->r), float_of(q->y), float_of(q->u_ff))
                           : ctrl.step(float_of(q->r), float_of(q->y));
      *u = bits_of(out);
    }
  }

  static pil::StepReply step(const pil::StepRequest& q) {
    // Manual mode as the host's in-process run sets it: set_manual() on
    // entering it (or for a new command), set_automatic() on leaving it.
    if ((q.flags & pil::kStepManual) != 0U) {
      if (ctrl.mode() != adrc::Mode::kManual || q.manual_u != manual_bits) {
        if constexpr (kQ15) {
          ctrl.set_manual(q15_of(q.manual_u));
        } else {
          ctrl.set_manual(float_of(q.manual_u));
        }
        manual_bits = q.manual_u;
      }
    } else if (ctrl.mode() == adrc::Mode::kManual) {
      ctrl.set_automatic();
    }
    pil::StepReply reply;
    const std::uint32_t first = g_counter.read();
    call_step(nullptr, &q, &reply.u);
    const std::uint32_t ticks = g_counter.elapsed(first, g_counter.read());
    reply.ticks = ticks > g_overhead ? ticks - g_overhead : 0U;
    reply.flags = flags_of(ctrl);
    return reply;
  }
};

struct Slot {
  pil::Family family;
  std::uint8_t order;
  pil::Arith arith;
  std::uint16_t set_bytes;
  adrc::Status (*configure)(const std::uint8_t*);
  pil::StepReply (*step)(const pil::StepRequest&);
};

template <typename C, bool kQ15>
constexpr Slot slot(pil::Family family, int order, pil::Arith arith) {
  return Slot{family, static_cast<std::uint8_t>(order), arith,
              static_cast<std::uint16_t>(sizeof(typename Runner<C, kQ15>::Set)), &Runner<C, kQ15>::configure,
              &Runner<C, kQ15>::step};
}

using adrc::Q15Precision;
using F = pil::Family;
using A = pil::Arith;
constexpr Slot kSlots[] = {
    slot<adrc::Adrc<float, 1>, false>(F::kAdrc, 1, A::kFloat),
    slot<adrc::Adrc<float, 2>, false>(F::kAdrc, 2, A::kFloat),
    slot<adrc::Pidf<float, 1>, false>(F::kPidf, 1, A::kFloat),
    slot<adrc::Pidf<float, 2>, false>(F::kPidf, 2, A::kFloat),
    slot<adrc::PidfExact<float, 1>, false>(F::kPidfExact, 1, A::kFloat),
    slot<adrc::PidfExact<float, 2>, false>(F::kPidfExact, 2, A::kFloat),
    slot<adrc::Q15Adrc<1, Q15Precision::kStandard>, true>(F::kAdrc, 1, A::kQ15Standard),
    slot<adrc::Q15Adrc<2, Q15Precision::kStandard>, true>(F::kAdrc, 2, A::kQ15Standard),
    slot<adrc::Q15Adrc<1, Q15Precision::kExtended>, true>(F::kAdrc, 1, A::kQ15Extended),
    slot<adrc::Q15Adrc<2, Q15Precision::kExtended>, true>(F::kAdrc, 2, A::kQ15Extended),
    slot<adrc::Q15Pidf<1, Q15Precision::kStandard>, true>(F::kPidf, 1, A::kQ15Standard),
    slot<adrc::Q15Pidf<2, Q15Precision::kStandard>, true>(F::kPidf, 2, A::kQ15Standard),
    slot<adrc::Q15Pidf<1, Q15Precision::kExtended>, true>(F::kPidf, 1, A::kQ15Extended),
    slot<adrc::Q15Pidf<2, Q15Precision::kExtended>, true>(F::kPidf, 2, A::kQ15Extended),
    slot<adrc::Q15PidfExact<1, Q15Precision::kStandard>, true>(F::kPidfExact, 1, A::kQ15Standard),
    slot<adrc::Q15PidfExact<2, Q15Precision::kStandard>, true>(F::kPidfExact, 2, A::kQ15Standard),
    slot<adrc::Q15PidfExact<1, Q15Precision::kExtended>, true>(F::kPidfExact, 1, A::kQ15Extended),
    slot<adrc::Q15PidfExact<2, Q15Precision::kExtended>, true>(F::kPidfExact, 2, A::kQ15Extended),
};

constexpr std::uint16_t max_set_bytes() {
  std::uint16_t m = 0;
  for (const Slot& s : kSlots) m = s.set_bytes > m ? s.set_bytes : m;
  return m;
}
static_assert(max_set_bytes() + pil::kSetHeaderBytes <= pil::kMaxPayload, "the largest set fits one frame");

const Slot* find_slot(pil::Family family, std::uint8_t order, pil::Arith arith) {
  for (const Slot& s : kSlots) {
    if (s.family == family && s.order == order && s.arith == arith) return &s;
  }
  return nullptr;
}

// ---- The session ---------------------------------------------------------
const Slot* g_active = nullptr;
bool g_session = false;
std::uint8_t g_last_sequence = 0;
std::uint8_t g_reply[pil::kMaxFrame];  // the last reply, unframed, for a resend
std::size_t g_reply_size = 0;

void send_frame(const std::uint8_t* frame, std::size_t n) {
  std::uint8_t encoded[pil::kMaxEncoded];
  const std::size_t m = pil::cobs_encode(frame, n, encoded);
  for (std::size_t i = 0; i < m; ++i) adrc::board::uart::transmit(encoded[i]);
}

void send_error(std::uint8_t sequence, pil::ErrorCode code) {
  std::uint8_t payload[pil::kErrorReplyBytes] = {static_cast<std::uint8_t>(code),
                                                 static_cast<std::uint8_t>(g_last_sequence + 1U)};
  std::uint8_t frame[pil::kMaxFrame];
  send_frame(frame, pil::build_frame(sequence, pil::Type::kError, payload, sizeof payload, frame));
}

/// Builds, caches and sends the reply to the request `sequence`.
void reply(std::uint8_t sequence, pil::Type type, const std::uint8_t* payload, std::size_t n) {
  g_reply_size = pil::build_frame(sequence, type, payload, n, g_reply);
  g_last_sequence = sequence;
  send_frame(g_reply, g_reply_size);
}

void on_hello(std::uint8_t sequence) {
  pil::HelloReply h;
  h.version_major = ADRC_VERSION_MAJOR;
  h.version_minor = ADRC_VERSION_MINOR;
  h.version_patch = ADRC_VERSION_PATCH;
  h.core = static_cast<pil::Core>(ADRC_PIL_CORE);
  h.counter = g_counter.kind();
  h.max_set_bytes = max_set_bytes();
  h.counter_hz = StepCounter::hz();
  h.overhead_ticks = g_overhead;
  std::uint8_t payload[pil::kHelloReplyFixedBytes + 32];
  pil::encode(h, payload);
  std::size_t n = pil::kHelloReplyFixedBytes;
  for (const char* c = adrc::board::kBoardName; *c != '\0' && n < sizeof payload; ++c) {
    payload[n++] = static_cast<std::uint8_t>(*c);
  }
  g_session = true;
  reply(sequence, pil::Type::kHelloReply, payload, n);
}

void on_set(std::uint8_t sequence, const std::uint8_t* payload, std::size_t n) {
  if (n < pil::kSetHeaderBytes) return send_error(sequence, pil::ErrorCode::kMalformed);
  const pil::SetHeader h = pil::decode_set_header(payload);
  if (n != pil::kSetHeaderBytes + h.set_bytes) return send_error(sequence, pil::ErrorCode::kMalformed);
  pil::SetStatus status;
  const Slot* s = find_slot(h.family, h.order, h.arith);
  if (h.version_major != ADRC_VERSION_MAJOR || h.version_minor != ADRC_VERSION_MINOR ||
      h.version_patch != ADRC_VERSION_PATCH) {
    status.result = pil::SetResult::kForeignVersion;
  } else if (s == nullptr) {
    status.result = pil::SetResult::kUnknownController;
  } else if (h.set_bytes != s->set_bytes) {
    status.result = pil::SetResult::kForeignSize;
    status.expected_bytes = s->set_bytes;
  } else {
    status.expected_bytes = s->set_bytes;
    const adrc::Status st = s->configure(payload + pil::kSetHeaderBytes);
    status.adrc_status = static_cast<std::uint8_t>(st);
    if (st == adrc::Status::kOk) {
      g_active = s;
      status.result = pil::SetResult::kInstalled;
    } else {
      status.result = pil::SetResult::kRefused;  // the controller in force stays as it was
    }
  }
  std::uint8_t out[pil::kSetStatusBytes];
  pil::encode(status, out);
  reply(sequence, pil::Type::kStatus, out, sizeof out);
}

void on_step(std::uint8_t sequence, const std::uint8_t* payload, std::size_t n) {
  if (n != pil::kStepRequestBytes) return send_error(sequence, pil::ErrorCode::kMalformed);
  if (g_active == nullptr) return send_error(sequence, pil::ErrorCode::kNoSet);
  const pil::StepReply r = g_active->step(pil::decode_step_request(payload));
  std::uint8_t out[pil::kStepReplyBytes];
  pil::encode(r, out);
  reply(sequence, pil::Type::kStepReply, out, sizeof out);
}

/// One received block (COBS-encoded, without its delimiter).
void on_block(const std::uint8_t* block, std::size_t size) {
  std::uint8_t frame[pil::kMaxEncoded];
  const std::size_t n = pil::cobs_decode(block, size, frame);
  if (n == static_cast<std::size_t>(-1) || !pil::crc_ok(frame, n)) {
    return send_error(n != static_cast<std::size_t>(-1) && n >= 2U ? frame[1] : 0U, pil::ErrorCode::kCrc);
  }
  const std::uint8_t sequence = frame[1];
  const auto type = static_cast<pil::Type>(frame[2]);
  const std::uint8_t* payload = frame + pil::kHeaderBytes;
  const std::size_t payload_size = n - pil::kHeaderBytes - pil::kCrcBytes;
  if (frame[0] != pil::kProtocolVersion) return send_error(sequence, pil::ErrorCode::kMalformed);
  if (type == pil::Type::kHello) return on_hello(sequence);  // any sequence number: a new session
  if (!g_session) return send_error(sequence, pil::ErrorCode::kSequence);
  if (sequence == g_last_sequence) return send_frame(g_reply, g_reply_size);  // a resend: the reply got lost
  if (sequence != static_cast<std::uint8_t>(g_last_sequence + 1U)) {
    return send_error(sequence, pil::ErrorCode::kSequence);
  }
  switch (type) {
    case pil::Type::kSet: return on_set(sequence, payload, payload_size);
    case pil::Type::kStep: return on_step(sequence, payload, payload_size);
    default: return send_error(sequence, pil::ErrorCode::kMalformed);
  }
}

/// The ticks of timing an empty call the way step() is timed.
std::uint32_t measure_overhead() {
  pil::StepRequest q;
  std::uint32_t u = 0;
  std::uint32_t least = 0xFFFFFFFFU;
  for (int i = 0; i < 8; ++i) {
    const std::uint32_t first = g_counter.read();
    adrc_pil_empty_step(nullptr, &q, &u);
    const std::uint32_t t = g_counter.elapsed(first, g_counter.read());
    least = t < least ? t : least;
  }
  return least;
}

pil::FrameReceiver g_receiver;

}  // namespace

int main() {
  adrc::board::init();
  g_counter.start();
  g_overhead = measure_overhead();
  for (;;) {
    std::uint8_t byte = 0;
    if (!adrc::board::uart::receive(byte)) continue;
    switch (g_receiver.feed(byte)) {
      case pil::FrameReceiver::Event::kFrame: on_block(g_receiver.block(), g_receiver.size()); break;
      case pil::FrameReceiver::Event::kTooLong: send_error(0, pil::ErrorCode::kTooLong); break;
      case pil::FrameReceiver::Event::kNone: break;
    }
  }
}
