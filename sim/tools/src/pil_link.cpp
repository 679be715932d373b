// The host's end of the PIL link: raw serial port, QEMU on a pty, lockstep
// requests with resends (adrc_tools/pil_link.hpp).
#include "adrc_tools/pil_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <regex>

#include "adrc_tools/usage_error.hpp"

namespace adrc::tools {
namespace {

double now_s() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

speed_t speed_of(unsigned baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    default:
      throw UsageError("--baud", "got " + std::to_string(baud) +
                                     "; allowed: 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000");
  }
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string parent_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

}  // namespace

// ---- SerialPort ------------------------------------------------------------
SerialPort::SerialPort(const std::string& path, unsigned baud) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0) throw PilError("cannot open " + path + ": " + std::strerror(errno));
  termios t{};
  if (::tcgetattr(fd_, &t) != 0) {
    ::close(fd_);
    throw PilError(path + " is not a serial port: " + std::strerror(errno));
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (baud != 0) {
    const speed_t s = speed_of(baud);
    ::cfsetispeed(&t, s);
    ::cfsetospeed(&t, s);
  }
  if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
    ::close(fd_);
    throw PilError("cannot set raw mode on " + path + ": " + std::strerror(errno));
  }
  ::tcflush(fd_, TCIOFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write_all(const std::uint8_t* data, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0) {
      if (errno == EAGAIN || errno == EINTR) {
        pollfd p{fd_, POLLOUT, 0};
        (void)::poll(&p, 1, 100);
        continue;
      }
      throw PilError("write to " + path_ + " failed: " + std::strerror(errno));
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

std::size_t SerialPort::read_some(std::uint8_t* data, std::size_t n, double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  const int ms = timeout_s <= 0.0 ? 0 : static_cast<int>(timeout_s * 1000.0 + 0.5);
  const int ready = ::poll(&p, 1, ms);
  if (ready <= 0) return 0;
  const ssize_t r = ::read(fd_, data, n);
  if (r < 0) {
    if (errno == EAGAIN || errno == EINTR) return 0;
    throw PilError("read from " + path_ + " failed: " + std::strerror(errno));
  }
  if (r == 0 && (p.revents & POLLHUP) != 0) {
    ::usleep(1000);  // the other end is not open (yet): a pty before QEMU connects
  }
  return static_cast<std::size_t>(r);
}

// ---- Presets and QEMU --------------------------------------------------------
PresetTarget preset_target(const std::string& preset) {
  if (preset == "m4f") return {preset, "stm32f4", "qemu-system-arm", "netduinoplus2", {}};
  if (preset == "m0plus") return {preset, "microbit", "qemu-system-arm", "microbit", {}};
  if (preset == "m3") return {preset, "mps2_an385", "qemu-system-arm", "mps2-an385", {}};
  if (preset == "m7") return {preset, "mps2_an500", "qemu-system-arm", "mps2-an500", {}};
  if (preset == "m33") return {preset, "mps2_an505", "qemu-system-arm", "mps2-an505", {}};
  if (preset == "rv32") return {preset, "riscv_virt", "qemu-system-riscv32", "virt", {"-bios", "none"}};
  throw UsageError("--target", "got '" + preset + "'; allowed: one of m4f, m0plus, m3, m7, m33, rv32");
}

std::string find_pil_image(const std::string& preset, const std::string& self) {
  const PresetTarget t = preset_target(preset);
  const std::string tail = preset + "/pil/adrc_pil_" + t.board + ".elf";
  char resolved[4096];
  std::string dir = ::realpath(self.c_str(), resolved) != nullptr ? parent_of(resolved) : std::string(".");
  std::vector<std::string> tried;
  for (;;) {
    for (const std::string& candidate : {dir + "/" + tail, dir + "/build/" + tail}) {
      if (file_exists(candidate)) return candidate;
    }
    if (dir == "/" || dir == ".") break;
    dir = parent_of(dir);
  }
  if (file_exists("build/" + tail)) return "build/" + tail;
  throw UsageError("--target", "no PIL image build/" + tail + " above " + self +
                                   " or in the working directory; allowed: a preset built with `cmake --workflow "
                                   "--preset " + preset + "`, or --image FILE.elf");
}

QemuTarget::QemuTarget(const std::string& preset, const std::string& image, const std::string& qemu_dir) {
  const PresetTarget t = preset_target(preset);
  if (!file_exists(image)) throw UsageError("--image", "no file '" + image + "'; allowed: a PIL image (.elf)");
  const std::string qemu = qemu_dir.empty() ? t.qemu : qemu_dir + "/" + t.qemu;
  std::vector<std::string> args = {qemu, "-M", t.machine};
  args.insert(args.end(), t.machine_args.begin(), t.machine_args.end());
  for (const char* a : {"-nographic", "-monitor", "none", "-serial", "pty", "-semihosting-config",
                        "enable=on,target=native", "-icount", "shift=0,sleep=off", "-kernel"}) {
    args.emplace_back(a);
  }
  args.push_back(image);
  int err[2];
  if (::pipe(err) != 0) throw PilError(std::string("pipe: ") + std::strerror(errno));
  pid_ = ::fork();
  if (pid_ < 0) throw PilError(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(err[1], 1);  // QEMU names the pty on stdout
    ::dup2(err[1], 2);
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::close(err[0]);
    ::close(err[1]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    std::fprintf(stderr, "cannot run %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(err[1]);
  stderr_fd_ = err[0];
  // "char device redirected to /dev/pts/N (label serial0)" on stdout.
  std::string seen;
  const double deadline = now_s() + 20.0;
  const std::regex pty_line("char device redirected to (/dev/[^ \n]+)");
  while (now_s() < deadline) {
    pollfd p{stderr_fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) > 0) {
      char buf[512];
      const ssize_t r = ::read(stderr_fd_, buf, sizeof buf);
      if (r <= 0) break;  // QEMU exited
      seen.append(buf, static_cast<std::size_t>(r));
      std::smatch m;
      if (std::regex_search(seen, m, pty_line)) {
        pty_ = m[1];
        ::fcntl(stderr_fd_, F_SETFL, ::fcntl(stderr_fd_, F_GETFL) | O_NONBLOCK);
        return;
      }
    }
  }
  const std::string command = [&] {
    std::string c;
    for (const auto& a : args) c += (c.empty() ? "" : " ") + a;
    return c;
  }();
  throw PilError("QEMU did not open a pseudo-terminal (" + command + "): " + seen);
}

std::string QemuTarget::diagnostics() {
  std::string out;
  char buf[512];
  for (;;) {
    const ssize_t r = ::read(stderr_fd_, buf, sizeof buf);
    if (r <= 0) break;
    out.append(buf, static_cast<std::size_t>(r));
  }
  return out;
}

QemuTarget::~QemuTarget() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100; ++i) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      ::usleep(10000);
    }
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
    }
  }
  if (stderr_fd_ >= 0) ::close(stderr_fd_);
}

// ---- PilLink -------------------------------------------------------------------
PilLink::PilLink(SerialPort& port, FaultInjection faults, double resend_timeout_s, double link_timeout_s)
    : port_(port), faults_(faults), resend_timeout_s_(resend_timeout_s), link_timeout_s_(link_timeout_s) {}

PilLink::Damage PilLink::next_damage() {
  ++transfers_;
  if (faults_.corrupt_every != 0 && transfers_ % faults_.corrupt_every == 0) return Damage::kCorrupt;
  if (faults_.drop_every != 0 && transfers_ % faults_.drop_every == 0) return Damage::kDrop;
  return Damage::kNone;
}

void PilLink::send(const std::vector<std::uint8_t>& frame) {
  std::vector<std::uint8_t> f = frame;
  if (session_) {  // the session's start is never damaged: the counts stay those of the run
    const Damage d = next_damage();
    if (d == Damage::kDrop) {
      ++stats_.dropped;
      return;
    }
    if (d == Damage::kCorrupt) {
      ++stats_.corrupted;
      f[pil::kHeaderBytes < f.size() - pil::kCrcBytes ? pil::kHeaderBytes : 2] ^= 0x10U;  // the CRC was computed before
    }
  }
  std::uint8_t encoded[pil::kMaxEncoded];
  const std::size_t n = pil::cobs_encode(f.data(), f.size(), encoded);
  port_.write_all(encoded, n);
  ++stats_.frames_sent;
}

PilLink::Reply PilLink::transact(pil::Type type, const std::vector<std::uint8_t>& payload) {
  const std::uint8_t sequence = type == pil::Type::kHello ? sequence_ : static_cast<std::uint8_t>(sequence_ + 1U);
  std::vector<std::uint8_t> frame(pil::kMaxFrame);
  frame.resize(pil::build_frame(sequence, type, payload.data(), payload.size(), frame.data()));
  const auto expected = static_cast<pil::Type>(static_cast<std::uint8_t>(type) | 0x80U);
  double last_heard = now_s();
  bool first = true;
  int error_frames = 0;  // in a row for this request: a target that keeps refusing it
  for (;;) {
    if (!first) ++stats_.frames_resent;
    first = false;
    send(frame);
    const double resend_at = now_s() + resend_timeout_s_;
    bool resend = false;
    while (!resend) {
      const double left = resend_at - now_s();
      if (left <= 0.0) {
        ++stats_.timeouts;
        break;
      }
      std::uint8_t buf[256];
      const std::size_t got = port_.read_some(buf, sizeof buf, left);
      for (std::size_t i = 0; i < got && !resend; ++i) {
        if (receiver_.feed(buf[i]) != pil::FrameReceiver::Event::kFrame) continue;
        std::uint8_t decoded[pil::kMaxEncoded];
        const std::size_t n = pil::cobs_decode(receiver_.block(), receiver_.size(), decoded);
        const Damage d = session_ ? next_damage() : Damage::kNone;
        if (d == Damage::kDrop) {
          ++stats_.dropped;
          continue;
        }
        if (d == Damage::kCorrupt && n != static_cast<std::size_t>(-1) && n > pil::kHeaderBytes) {
          ++stats_.corrupted;
          decoded[pil::kHeaderBytes < n - pil::kCrcBytes ? pil::kHeaderBytes : 2] ^= 0x10U;
        }
        if (n == static_cast<std::size_t>(-1) || !pil::crc_ok(decoded, n)) {
          ++stats_.crc_errors;
          resend = true;  // a damaged reply: ask again (the target answers a resend from its cache)
          break;
        }
        last_heard = now_s();
        if (decoded[0] != pil::kProtocolVersion) {
          throw PilError("the target speaks PIL protocol version " + std::to_string(decoded[0]) + ", this host " +
                         std::to_string(pil::kProtocolVersion));
        }
        if (decoded[1] != sequence) continue;  // a stale reply to an earlier resend
        const auto got_type = static_cast<pil::Type>(decoded[2]);
        Reply reply{got_type, std::vector<std::uint8_t>(decoded + pil::kHeaderBytes, decoded + n - pil::kCrcBytes)};
        if (got_type == pil::Type::kError) {
          ++stats_.error_frames;
          const auto code = reply.payload.empty() ? pil::ErrorCode::kMalformed : static_cast<pil::ErrorCode>(reply.payload[0]);
          if (code == pil::ErrorCode::kCrc) {
            ++stats_.crc_errors;
          } else if (code != pil::ErrorCode::kSequence && code != pil::ErrorCode::kTooLong) {
            throw PilError(std::string("the target refused the request: ") + to_string(code));
          }
          if (++error_frames > 64) {
            throw PilError(std::string("the target answers request ") + std::to_string(sequence) +
                           " with error frames only (last: " + to_string(code) + ")");
          }
          resend = true;
          break;
        }
        if (got_type != expected) continue;
        if (type == pil::Type::kHello) session_ = true;
        sequence_ = sequence;
        return reply;
      }
    }
    if (now_s() - last_heard > link_timeout_s_) {
      throw PilError("the link is silent: no valid frame from the target for " + std::to_string(link_timeout_s_) +
                     " s (request " + std::to_string(sequence) + " sent " +
                     std::to_string(stats_.frames_resent + 1) + " times); check the wiring, the baud rate and the image");
    }
  }
}

pil::HelloReply PilLink::hello(std::string* board_name) {
  const LinkStats before = stats_;
  // Any number starts a session; a new one each time, so that a stale reply
  // of an earlier session is not taken for this one's.
  sequence_ = static_cast<std::uint8_t>(static_cast<std::uint64_t>(now_s() * 1000.0) & 0xFFU);
  const Reply r = transact(pil::Type::kHello, {});
  stats_ = before;
  if (r.payload.size() < pil::kHelloReplyFixedBytes) throw PilError("the target's hello reply is too short");
  if (board_name != nullptr) {
    board_name->assign(r.payload.begin() + static_cast<std::ptrdiff_t>(pil::kHelloReplyFixedBytes), r.payload.end());
  }
  return pil::decode_hello_reply(r.payload.data());
}

const char* to_string(pil::SetResult r) {
  switch (r) {
    case pil::SetResult::kInstalled: return "installed";
    case pil::SetResult::kForeignVersion: return "foreign-version";
    case pil::SetResult::kUnknownController: return "unknown-controller";
    case pil::SetResult::kForeignSize: return "foreign-size";
    case pil::SetResult::kRefused: return "refused";
  }
  return "?";
}
const char* to_string(pil::ErrorCode c) {
  switch (c) {
    case pil::ErrorCode::kCrc: return "crc";
    case pil::ErrorCode::kSequence: return "sequence";
    case pil::ErrorCode::kMalformed: return "malformed";
    case pil::ErrorCode::kNoSet: return "no-set";
    case pil::ErrorCode::kTooLong: return "too-long";
  }
  return "?";
}
const char* to_string(pil::Core c) {
  switch (c) {
    case pil::Core::kM4f: return "m4f";
    case pil::Core::kM0plus: return "m0plus";
    case pil::Core::kM3: return "m3";
    case pil::Core::kM7: return "m7";
    case pil::Core::kM33: return "m33";
    case pil::Core::kRv32: return "rv32";
    case pil::Core::kUnknown: break;
  }
  return "unknown";
}
const char* to_string(pil::Counter c) {
  switch (c) {
    case pil::Counter::kDwtCycles: return "dwt";
    case pil::Counter::kSysTick: return "systick";
    case pil::Counter::kMinstret: return "minstret";
  }
  return "?";
}

}  // namespace adrc::tools
