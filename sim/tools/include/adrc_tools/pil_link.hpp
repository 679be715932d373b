// adrc_tools/pil_link.hpp: the host's end of the processor-in-the-loop link
// (docs/pil.md, pil/pil_protocol.hpp): a serial port in raw
// mode (a board's USB-serial adapter, or QEMU's pseudo-terminal), QEMU
// started with a PIL image, and the lockstep request/reply with resends,
// timeouts and host-side fault injection. Host only (POSIX); throws
// PilError.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "pil_protocol.hpp"

namespace adrc::tools {

/// A failure of the link or of the target (not of the command line).
class PilError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A serial port in raw mode (8N1, no flow control, no echo), closed on destruction.
class SerialPort {
 public:
  /// Opens `path`; baud 0 leaves the rate as it is (a pseudo-terminal has none).
  SerialPort(const std::string& path, unsigned baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  void write_all(const std::uint8_t* data, std::size_t n);
  /// Reads what is there, waiting at most timeout_s for the first byte; 0 bytes on a timeout.
  std::size_t read_some(std::uint8_t* data, std::size_t n, double timeout_s);

 private:
  int fd_ = -1;
  std::string path_;
};

/// QEMU running a PIL image with its first UART on a pseudo-terminal and
/// -icount shift=0 (one instruction per nanosecond of virtual time); killed
/// (SIGTERM, then SIGKILL) on destruction.
class QemuTarget {
 public:
  /// preset: m4f, m0plus, m3, m7, m33 or rv32; qemu_dir: where the
  /// qemu-system-* binaries are ("" = PATH).
  QemuTarget(const std::string& preset, const std::string& image, const std::string& qemu_dir = {});
  ~QemuTarget();
  QemuTarget(const QemuTarget&) = delete;
  QemuTarget& operator=(const QemuTarget&) = delete;
  [[nodiscard]] const std::string& pty() const { return pty_; }
  /// What QEMU wrote on stderr (besides the pty line), for error messages.
  [[nodiscard]] std::string diagnostics();

 private:
  int pid_ = -1;
  int stderr_fd_ = -1;
  std::string pty_;
};

/// The board a preset's QEMU runs (adrc_pil_<board>.elf) and its machine.
struct PresetTarget {
  std::string preset, board, qemu, machine;
  std::vector<std::string> machine_args;
};
/// Throws UsageError for an unknown preset.
[[nodiscard]] PresetTarget preset_target(const std::string& preset);
/// The PIL image of a preset: build/<preset>/pil/adrc_pil_<board>.elf
/// under an ancestor of the directory of `self` (this program) or under the
/// working directory. Throws UsageError (naming --image) when there is none.
[[nodiscard]] std::string find_pil_image(const std::string& preset, const std::string& self);

/// Host-side damage to frames, counted over every frame the host sends or
/// receives (1, 2, 3, ...): every Nth is corrupted (one bit of its payload
/// flipped, so its CRC fails) or dropped (never written, or discarded when
/// read); 0 = never. Corruption wins where both fall on the same frame.
struct FaultInjection {
  unsigned corrupt_every = 0;
  unsigned drop_every = 0;
};

struct LinkStats {
  std::uint64_t frames_sent = 0;     ///< requests written (resends included, dropped ones not)
  std::uint64_t frames_resent = 0;   ///< requests sent again after a timeout, an error frame or a bad reply
  std::uint64_t crc_errors = 0;      ///< replies whose CRC failed here plus kCrc error frames from the target
  std::uint64_t error_frames = 0;    ///< error frames from the target (any code)
  std::uint64_t timeouts = 0;        ///< resend timeouts expired
  std::uint64_t corrupted = 0;       ///< frames damaged by FaultInjection
  std::uint64_t dropped = 0;         ///< frames dropped by FaultInjection
};

/// Lockstep requests: one frame in flight, resent until its reply arrives.
class PilLink {
 public:
  PilLink(SerialPort& port, FaultInjection faults, double resend_timeout_s, double link_timeout_s);
  struct Reply {
    pil::Type type;
    std::vector<std::uint8_t> payload;
  };
  /// Sends a request and returns its reply (type request | 0x80). Throws
  /// PilError when no valid frame arrives for link_timeout_s, or when the
  /// target answers with an error frame other than kCrc or kSequence after
  /// a resend (a malformed request, a step before a set).
  Reply transact(pil::Type type, const std::vector<std::uint8_t>& payload);
  /// kHello until the target answers (its start-up and QEMU's pty
  /// connection take a moment); resends of it are not counted in stats().
  pil::HelloReply hello(std::string* board_name);
  [[nodiscard]] const LinkStats& stats() const { return stats_; }

 private:
  enum class Damage { kNone, kCorrupt, kDrop };
  Damage next_damage();
  void send(const std::vector<std::uint8_t>& frame);
  SerialPort& port_;
  FaultInjection faults_;
  double resend_timeout_s_, link_timeout_s_;
  std::uint8_t sequence_ = 0;
  bool session_ = false;
  std::uint64_t transfers_ = 0;
  LinkStats stats_;
  pil::FrameReceiver receiver_;
};

/// Short names for the protocol's enumerations (docs/pil.md).
[[nodiscard]] const char* to_string(pil::SetResult r);
[[nodiscard]] const char* to_string(pil::ErrorCode c);
[[nodiscard]] const char* to_string(pil::Core c);
[[nodiscard]] const char* to_string(pil::Counter c);

}  // namespace adrc::tools
