// pil/pil_protocol.hpp: the processor-in-the-loop protocol
// between `adrc pil` (the host) and the PIL image (pil/
// pil_firmware.cpp), one header for both sides (freestanding C++17: no heap,
// no exceptions, no floating point). docs/pil.md describes it in full.
//
// A frame, before framing: version (1 byte), sequence number (1), type (1),
// payload (0 ... kMaxPayload bytes), CRC (2, little-endian). The CRC is
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0,
// check value 0x29B1 for "123456789") over version ... payload. Every
// multi-byte field is little-endian. On the wire each frame is COBS-encoded
// (consistent overhead byte stuffing) and ends with one 0x00: the receiver
// resynchronises at the next 0x00 after a lost or damaged byte, which a
// length prefix cannot do once the length itself is damaged.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace adrc::pil {

inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderBytes = 3;  ///< version, sequence, type
inline constexpr std::size_t kCrcBytes = 2;
inline constexpr std::size_t kMaxPayload = 240;
inline constexpr std::size_t kMaxFrame = kHeaderBytes + kMaxPayload + kCrcBytes;
/// COBS adds one byte per started run of 254, plus the delimiter.
inline constexpr std::size_t kMaxEncoded = kMaxFrame + kMaxFrame / 254 + 2;

/// Frame types. Requests come from the host; each has one reply type
/// (request | 0x80), and any request may be answered by kError instead.
enum class Type : std::uint8_t {
  kHello = 0x01,       ///< no payload; starts a session (any sequence number)
  kSet = 0x02,         ///< SetHeader + the coefficient set's bytes
  kStep = 0x03,        ///< StepRequest
  kHelloReply = 0x81,  ///< HelloReply
  kStatus = 0x82,      ///< SetStatus
  kStepReply = 0x83,   ///< StepReply
  kError = 0xFF,       ///< ErrorReply: the request was not carried out
};

/// Controller families (the set frame's `family`).
enum class Family : std::uint8_t { kAdrc = 0, kPidf = 1, kPidfExact = 2 };
/// Arithmetic of a set: float, or Q15 in its standard or extended precision.
enum class Arith : std::uint8_t { kFloat = 0, kQ15Standard = 1, kQ15Extended = 2 };
/// Which counter the image times step() with.
enum class Counter : std::uint8_t {
  kDwtCycles = 0,  ///< DWT CYCCNT: core cycles
  kSysTick = 1,    ///< SysTick running free at the core clock (under QEMU -icount shift=0: 1e9 / Hz instructions per count)
  kMinstret = 2,   ///< RISC-V minstret: retired instructions
};
/// The core an image is built for (the preset).
enum class Core : std::uint8_t { kUnknown = 0, kM4f = 1, kM0plus = 2, kM3 = 3, kM7 = 4, kM33 = 5, kRv32 = 6 };

/// What a set frame got (SetStatus::pil_status).
enum class SetResult : std::uint8_t {
  kInstalled = 0,          ///< configure(set) returned kOk: the controller runs this set
  kForeignVersion = 1,     ///< the set's library version is not the image's
  kUnknownController = 2,  ///< family, order or arithmetic the image does not have
  kForeignSize = 3,        ///< sizeof the set differs from the image's set of that controller
  kRefused = 4,            ///< configure(set) refused it: SetStatus::adrc_status says why
};

/// Why a request was not carried out (ErrorReply::code). The controller is untouched.
enum class ErrorCode : std::uint8_t {
  kCrc = 1,        ///< the CRC does not match
  kSequence = 2,   ///< neither the next sequence number nor the last one (a resend)
  kMalformed = 3,  ///< unknown version or type, or a payload of the wrong length
  kNoSet = 4,      ///< a step before any set was installed
  kTooLong = 5,    ///< more bytes than kMaxEncoded before the delimiter
};

/// Step request flags.
inline constexpr std::uint8_t kStepHasFeedForward = 1U << 0;  ///< step(r, y, u_ff) instead of step(r, y)
inline constexpr std::uint8_t kStepManual = 1U << 1;          ///< manual mode with command manual_u
/// Step reply flags: the controller's reports after the step.
inline constexpr std::uint8_t kFlagFault = 1U << 0;      ///< fault() (float controllers; Q15 has none: 0)
inline constexpr std::uint8_t kFlagSaturated = 1U << 1;  ///< saturated() (Q15; float has none: 0)
inline constexpr std::uint8_t kFlagManual = 1U << 2;     ///< mode() == Mode::kManual
inline constexpr std::uint8_t kFlagLimited = 1U << 3;    ///< limited(), where the controller has it; else 0

// ---- Payloads (serialised field by field, little-endian) ----------------
inline constexpr std::size_t kSetHeaderBytes = 8;
struct SetHeader {
  Family family = Family::kAdrc;
  std::uint8_t order = 1;
  Arith arith = Arith::kFloat;
  std::uint8_t version_major = 0, version_minor = 0, version_patch = 0;
  std::uint16_t set_bytes = 0;  ///< sizeof the Designed<Coefficients> that follows
};
inline constexpr std::size_t kStepRequestBytes = 17;
/// r, y, u_ff, manual_u: float bits (Arith::kFloat) or a Q15 raw value
/// sign-extended to 32 bits (the Q15 arithmetics).
struct StepRequest {
  std::uint32_t r = 0, y = 0, u_ff = 0, manual_u = 0;
  std::uint8_t flags = 0;
};
inline constexpr std::size_t kStepReplyBytes = 9;
struct StepReply {
  std::uint32_t u = 0;      ///< as StepRequest's values
  std::uint8_t flags = 0;   ///< kFlag*
  std::uint32_t ticks = 0;  ///< counter ticks of the step() call, the empty measurement subtracted
};
inline constexpr std::size_t kSetStatusBytes = 4;
struct SetStatus {
  SetResult result = SetResult::kInstalled;
  std::uint8_t adrc_status = 0;  ///< adrc::Status of configure() (kRefused), else 0
  std::uint16_t expected_bytes = 0;  ///< sizeof the image's set of that controller (0: none)
};
inline constexpr std::size_t kHelloReplyFixedBytes = 16;
/// HelloReply: the fixed part, then the board's name (up to 32 bytes, no NUL).
struct HelloReply {
  std::uint8_t version_major = 0, version_minor = 0, version_patch = 0;
  Core core = Core::kUnknown;
  Counter counter = Counter::kSysTick;
  std::uint8_t reserved = 0;
  std::uint16_t max_set_bytes = 0;
  std::uint32_t counter_hz = 0;        ///< rate of the counter's ticks (core clock; minstret: 0)
  std::uint32_t overhead_ticks = 0;    ///< the empty measurement, subtracted from every StepReply::ticks
};
inline constexpr std::size_t kErrorReplyBytes = 2;
struct ErrorReply {
  ErrorCode code = ErrorCode::kMalformed;
  std::uint8_t expected_sequence = 0;  ///< the sequence number the image takes next
};

// ---- Byte order ---------------------------------------------------------
inline void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(v) >> 8U);
}
inline void put32(std::uint8_t* p, std::uint32_t v) {
  for (unsigned i = 0; i < 4U; ++i) p[i] = static_cast<std::uint8_t>(v >> (8U * i));
}
inline std::uint16_t get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8U));
}
inline std::uint32_t get32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

inline void encode(const SetHeader& h, std::uint8_t* p) {
  p[0] = static_cast<std::uint8_t>(h.family);
  p[1] = h.order;
  p[2] = static_cast<std::uint8_t>(h.arith);
  p[3] = h.version_major;
  p[4] = h.version_minor;
  p[5] = h.version_patch;
  put16(p + 6, h.set_bytes);
}
inline SetHeader decode_set_header(const std::uint8_t* p) {
  SetHeader h;
  h.family = static_cast<Family>(p[0]);
  h.order = p[1];
  h.arith = static_cast<Arith>(p[2]);
  h.version_major = p[3];
  h.version_minor = p[4];
  h.version_patch = p[5];
  h.set_bytes = get16(p + 6);
  return h;
}
inline void encode(const StepRequest& s, std::uint8_t* p) {
  put32(p, s.r);
  put32(p + 4, s.y);
  put32(p + 8, s.u_ff);
  put32(p + 12, s.manual_u);
  p[16] = s.flags;
}
inline StepRequest decode_step_request(const std::uint8_t* p) {
  return StepRequest{get32(p), get32(p + 4), get32(p + 8), get32(p + 12), p[16]};
}
inline void encode(const StepReply& s, std::uint8_t* p) {
  put32(p, s.u);
  p[4] = s.flags;
  put32(p + 5, s.ticks);
}
inline StepReply decode_step_reply(const std::uint8_t* p) { return StepReply{get32(p), p[4], get32(p + 5)}; }
inline void encode(const SetStatus& s, std::uint8_t* p) {
  p[0] = static_cast<std::uint8_t>(s.result);
  p[1] = s.adrc_status;
  put16(p + 2, s.expected_bytes);
}
inline SetStatus decode_set_status(const std::uint8_t* p) {
  return SetStatus{static_cast<SetResult>(p[0]), p[1], get16(p + 2)};
}
inline void encode(const HelloReply& h, std::uint8_t* p) {
  p[0] = h.version_major;
  p[1] = h.version_minor;
  p[2] = h.version_patch;
  p[3] = static_cast<std::uint8_t>(h.core);
  p[4] = static_cast<std::uint8_t>(h.counter);
  p[5] = h.reserved;
  put16(p + 6, h.max_set_bytes);
  put32(p + 8, h.counter_hz);
  put32(p + 12, h.overhead_ticks);
}
inline HelloReply decode_hello_reply(const std::uint8_t* p) {
  HelloReply h;
  h.version_major = p[0];
  h.version_minor = p[1];
  h.version_patch = p[2];
  h.core = static_cast<Core>(p[3]);
  h.counter = static_cast<Counter>(p[4]);
  h.reserved = p[5];
  h.max_set_bytes = get16(p + 6);
  h.counter_hz = get32(p + 8);
  h.overhead_ticks = get32(p + 12);
  return h;
}

// ---- CRC-16/CCITT-FALSE -------------------------------------------------
[[nodiscard]] constexpr std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t n,
                                                  std::uint16_t crc = 0xFFFF) {
  std::uint32_t c = crc;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= static_cast<std::uint32_t>(data[i]) << 8U;
    for (int bit = 0; bit < 8; ++bit) {
      c = ((c & 0x8000U) != 0U ? ((c << 1U) ^ 0x1021U) : (c << 1U)) & 0xFFFFU;
    }
  }
  return static_cast<std::uint16_t>(c);
}
namespace internal {
inline constexpr std::uint8_t kCheckInput[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
}  // namespace internal
static_assert(crc16_ccitt(internal::kCheckInput, 9) == 0x29B1, "CRC-16/CCITT-FALSE check value");

/// Builds an unframed frame into `out` (at least kHeaderBytes + n + kCrcBytes
/// bytes): header, payload, CRC. Returns its length.
inline std::size_t build_frame(std::uint8_t sequence, Type type, const std::uint8_t* payload, std::size_t n,
                               std::uint8_t* out) {
  out[0] = kProtocolVersion;
  out[1] = sequence;
  out[2] = static_cast<std::uint8_t>(type);
  if (n != 0U) std::memcpy(out + kHeaderBytes, payload, n);
  put16(out + kHeaderBytes + n, crc16_ccitt(out, kHeaderBytes + n));
  return kHeaderBytes + n + kCrcBytes;
}

/// True if a decoded frame of length n is long enough and its CRC matches.
[[nodiscard]] inline bool crc_ok(const std::uint8_t* frame, std::size_t n) {
  if (n < kHeaderBytes + kCrcBytes) return false;
  return crc16_ccitt(frame, n - kCrcBytes) == get16(frame + n - kCrcBytes);
}

// ---- COBS ---------------------------------------------------------------
/// COBS-encodes n bytes into out (room for n + n / 254 + 2) and appends the
/// 0x00 delimiter. Returns the encoded length, delimiter included.
inline std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out) {
  std::size_t code_at = 0, o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] == 0U) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      if (++code == 0xFFU) {
        out[code_at] = code;
        code_at = o++;
        code = 1;
      }
    }
  }
  out[code_at] = code;
  out[o++] = 0U;
  return o;
}

/// Decodes one COBS block (without its delimiter) in place into out (room
/// for n bytes). Returns the decoded length, or SIZE_MAX if malformed.
inline std::size_t cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out) {
  std::size_t i = 0, o = 0;
  while (i < n) {
    const std::uint8_t code = in[i++];
    if (code == 0U) return static_cast<std::size_t>(-1);
    for (std::uint8_t k = 1; k < code; ++k) {
      if (i >= n || in[i] == 0U) return static_cast<std::size_t>(-1);
      out[o++] = in[i++];
    }
    if (code != 0xFFU && i < n) out[o++] = 0U;
  }
  return o;
}

/// Collects bytes up to each 0x00 delimiter (polled, one byte at a time).
class FrameReceiver {
 public:
  enum class Event : std::uint8_t { kNone, kFrame, kTooLong };
  /// Feeds one byte. kFrame: a complete block is in block()/size() (still
  /// COBS-encoded); kTooLong: more than kMaxEncoded bytes arrived before a
  /// delimiter (dropped up to the next one). Empty blocks are skipped.
  Event feed(std::uint8_t byte) {
    if (byte == 0U) {
      const bool overflow = overflow_;
      overflow_ = false;
      size_ = filled_;
      filled_ = 0;
      if (overflow) return Event::kTooLong;
      return size_ == 0U ? Event::kNone : Event::kFrame;
    }
    if (filled_ < sizeof buffer_) {
      buffer_[filled_++] = byte;
    } else {
      overflow_ = true;
    }
    return Event::kNone;
  }
  [[nodiscard]] const std::uint8_t* block() const { return buffer_; }
  [[nodiscard]] std::size_t size() const { return size_; }

 private:
  std::uint8_t buffer_[kMaxEncoded] = {};
  std::size_t filled_ = 0, size_ = 0;
  bool overflow_ = false;
};

}  // namespace adrc::pil
