// `adrc pil`: the closed loop of `adrc sim` with the controller on a target
// (adrc_tools/pil_run.hpp, docs/pil.md).
#include "adrc_tools/pil_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <type_traits>

#include "adrc/adrc.hpp"
#include "adrc/fixed_point.hpp"
#include "adrc/pidf.hpp"
#include "adrc/pidf_exact.hpp"
#include "adrc/q15_design.hpp"
#include "adrc/q15_pidf_exact.hpp"
#include "adrc/version.h"
#include "adrc_tools/usage_error.hpp"

namespace adrc::tools {
namespace {

/// The set frame's header and the set's bytes.
struct SetFrame {
  pil::SetHeader header;
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint8_t> payload() const {
    std::vector<std::uint8_t> p(pil::kSetHeaderBytes + bytes.size());
    pil::encode(header, p.data());
    if (!bytes.empty()) std::memcpy(p.data() + pil::kSetHeaderBytes, bytes.data(), bytes.size());
    return p;
  }
};

template <typename Set>
SetFrame frame_of(const Set& set, pil::Family family, int order, pil::Arith arith) {
  static_assert(std::is_trivially_copyable_v<Set>, "a set travels as its bytes");
  SetFrame f;
  f.header.family = family;
  f.header.order = static_cast<std::uint8_t>(order);
  f.header.arith = arith;
  f.header.version_major = ADRC_VERSION_MAJOR;
  f.header.version_minor = ADRC_VERSION_MINOR;
  f.header.version_patch = ADRC_VERSION_PATCH;
  f.header.set_bytes = static_cast<std::uint16_t>(sizeof set);
  f.bytes.resize(sizeof set);
  std::memcpy(f.bytes.data(), &set, sizeof set);
  return f;
}

template <typename T>
OutputLimits<T> limits_of(const RunSpec& s) {
  OutputLimits<T> l;
  if (s.u_min) l.u_min = static_cast<T>(*s.u_min);
  if (s.u_max) l.u_max = static_cast<T>(*s.u_max);
  if (s.rate_per_s) l.rate_per_s = static_cast<T>(*s.rate_per_s);
  return l;
}

pil::Family family_of(ControllerKind k) {
  return k == ControllerKind::kPidf ? pil::Family::kPidf
         : k == ControllerKind::kPidfExact ? pil::Family::kPidfExact
                                           : pil::Family::kAdrc;
}

/// The set the in-process run installs (closed_loop_run.cpp designs the same).
template <int N>
SetFrame design_set(const RunSpec& s, const Q15Scaling& scaling) {
  const Seconds h{s.sample_period_s};
  const pil::Family family = family_of(s.controller);
  if (s.arithmetic == Arithmetic::kFloat) {
    if (s.controller == ControllerKind::kAdrc) {
      return frame_of(Adrc<float, N>::design(s.design, h, limits_of<float>(s)), family, N, pil::Arith::kFloat);
    }
    if (s.controller == ControllerKind::kPidfExact) {
      return frame_of(PidfExact<float, N>::design(s.design, h, limits_of<float>(s)), family, N, pil::Arith::kFloat);
    }
    PidfOptions<float> options;
    options.limits = limits_of<float>(s);
    return frame_of(Pidf<float, N>::design(s.design, h, options), family, N, pil::Arith::kFloat);
  }
  const OutputLimits<double> limits = limits_of<double>(s);
  const auto q15 = [&](const auto& set) {
    const pil::Arith arith =
        set.coefficients.precision == Q15Precision::kExtended ? pil::Arith::kQ15Extended : pil::Arith::kQ15Standard;
    return frame_of(set, family, N, arith);
  };
  if (s.controller == ControllerKind::kAdrc) return q15(design_q15_adrc<N>(s.design, h, scaling, limits));
  if (s.controller == ControllerKind::kPidfExact) return q15(design_q15_pidf_exact<N>(s.design, h, scaling, limits));
  return q15(design_q15_pidf<N>(s.design, h, scaling, limits));
}

std::uint32_t bits_of(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}
float float_of(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
std::uint32_t raw_of(Q15 q) { return static_cast<std::uint32_t>(static_cast<std::int32_t>(q.raw())); }

/// The controller on the target, converting as closed_loop_run.cpp's
/// adaptors do (float: static_cast; Q15: Q15::from_double of the value over
/// its full scale, the command's Q15 times U).
class TargetController : public ExternalController {
 public:
  TargetController(PilLink& link, const RunSpec& s, bool q15, const Q15Scaling& scaling)
      : link_(link), spec_(s), q15_(q15), scaling_(scaling) {}
  double step(std::size_t /*k*/, double r, double y, bool manual) override {
    pil::StepRequest q;
    const double manual_u = spec_.manual_until ? spec_.manual_until->second : 0.0;
    if (q15_) {
      q.r = raw_of(Q15::from_double(r / scaling_.y_full_scale));
      q.y = raw_of(Q15::from_double(y / scaling_.y_full_scale));
      if (spec_.u_ff) q.u_ff = raw_of(Q15::from_double(*spec_.u_ff / scaling_.u_full_scale));
      if (manual) q.manual_u = raw_of(Q15::from_double(manual_u / scaling_.u_full_scale));
    } else {
      q.r = bits_of(static_cast<float>(r));
      q.y = bits_of(static_cast<float>(y));
      if (spec_.u_ff) q.u_ff = bits_of(static_cast<float>(*spec_.u_ff));
      if (manual) q.manual_u = bits_of(static_cast<float>(manual_u));
    }
    if (spec_.u_ff) q.flags = static_cast<std::uint8_t>(q.flags | pil::kStepHasFeedForward);
    if (manual) q.flags = static_cast<std::uint8_t>(q.flags | pil::kStepManual);
    std::vector<std::uint8_t> payload(pil::kStepRequestBytes);
    pil::encode(q, payload.data());
    const PilLink::Reply reply = link_.transact(pil::Type::kStep, payload);
    if (reply.payload.size() != pil::kStepReplyBytes) throw PilError("a step reply of the wrong length");
    const pil::StepReply a = pil::decode_step_reply(reply.payload.data());
    ticks.push_back(a.ticks);
    flags.push_back(a.flags);
    if (q15_) {
      return Q15::from_raw(static_cast<std::int16_t>(a.u & 0xFFFFU)).to_double() * scaling_.u_full_scale;
    }
    return static_cast<double>(float_of(a.u));
  }
  std::vector<std::uint32_t> ticks;
  std::vector<std::uint8_t> flags;

 private:
  PilLink& link_;
  const RunSpec& spec_;
  bool q15_;
  Q15Scaling scaling_;
};

pil::SetStatus send_set(PilLink& link, const std::vector<std::uint8_t>& payload) {
  const PilLink::Reply r = link.transact(pil::Type::kSet, payload);
  if (r.payload.size() != pil::kSetStatusBytes) throw PilError("a set status of the wrong length");
  return pil::decode_set_status(r.payload.data());
}

std::string status_name(std::uint8_t raw) { return to_string(static_cast<Status>(raw)); }

nlohmann::ordered_json status_json(const pil::SetStatus& st) {
  nlohmann::ordered_json j;
  j["result"] = to_string(st.result);
  if (st.result == pil::SetResult::kRefused || st.result == pil::SetResult::kInstalled) {
    j["adrc_status"] = status_name(st.adrc_status);
  }
  j["expected_bytes"] = st.expected_bytes;
  return j;
}

/// The foreign set of a defect, from the real one; and the result it must get.
SetFrame foreign_set(const SetFrame& real, const std::string& defect, const RunSpec& s, pil::SetResult* expect) {
  SetFrame f = real;
  if (defect == "version") {
    f.header.version_major = static_cast<std::uint8_t>(f.header.version_major + 1U);
    *expect = pil::SetResult::kForeignVersion;
  } else if (defect == "size") {
    f.bytes.resize(f.bytes.size() + 4, 0);
    f.header.set_bytes = static_cast<std::uint16_t>(f.bytes.size());
    *expect = pil::SetResult::kForeignSize;
  } else if (defect == "controller") {
    f.header.family = static_cast<pil::Family>(7);
    *expect = pil::SetResult::kUnknownController;
  } else {  // precision
    if (real.header.arith != pil::Arith::kQ15Extended) {
      throw UsageError("--foreign", "precision needs a Q15 design of the extended precision (e.g. a higher rate: "
                                    "a smaller --h); allowed: version, size, controller, or such a design");
    }
    f.header.arith = pil::Arith::kQ15Standard;  // the standard-precision controller cannot hold it
    *expect = pil::SetResult::kRefused;
  }
  (void)s;
  return f;
}

double rounded(double x, int digits) {
  if (!std::isfinite(x)) return x;
  const double scale = std::pow(10.0, digits);
  return std::round(x * scale) / scale;
}

}  // namespace

PilResult run_pil(const PilOptions& o) {
  const RunSpec& s = o.spec;
  if (s.controller == ControllerKind::kSuggested) {
    throw UsageError("--controller", "the suggested controller has no firmware; allowed: adrc, pidf or pidf-exact");
  }
  if (s.arithmetic == Arithmetic::kDouble) {
    throw UsageError("--arith", "the PIL image runs float and Q15 controllers; allowed: float or q15");
  }
  if (o.set_out.empty() && o.target.empty() == o.port.empty()) {
    throw UsageError("--target/--port", "allowed: exactly one of --target PRESET (QEMU) and --port TTY (a board)");
  }
  if (!o.foreign.empty() && o.foreign != "version" && o.foreign != "size" && o.foreign != "controller" &&
      o.foreign != "precision") {
    throw UsageError("--foreign", "got '" + o.foreign + "'; allowed: one of version, size, controller, precision");
  }
  // The same run in process: the reference, and the checks of the options.
  const RunResult reference = run_closed_loop(s);
  const bool q15 = s.arithmetic == Arithmetic::kQ15;
  const Q15Scaling scaling = q15 ? *reference.scaling : Q15Scaling{};
  const SetFrame set = s.design.order == 1 ? design_set<1>(s, scaling) : design_set<2>(s, scaling);

  if (!o.set_out.empty()) {
    const std::vector<std::uint8_t> payload = set.payload();
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(o.set_out.c_str(), "wb"), &std::fclose);
    if (!file || std::fwrite(payload.data(), 1, payload.size(), file.get()) != payload.size()) {
      throw UsageError("--set-out", "cannot write '" + o.set_out + "'; allowed: a writable file");
    }
    PilResult out;
    out.run = reference;
    out.summary["set_out"] = o.set_out;
    out.summary["set_bytes"] = set.bytes.size();
    out.summary["arith"] = set.header.arith == pil::Arith::kFloat ? "float" : set.header.arith == pil::Arith::kQ15Standard ? "q15" : "q15-extended";
    return out;
  }
  std::unique_ptr<QemuTarget> qemu;
  std::string image, port = o.port;
  if (!o.target.empty()) {
    image = o.image.empty() ? find_pil_image(o.target, o.self) : o.image;
    qemu = std::make_unique<QemuTarget>(o.target, image, o.qemu_dir);
    port = qemu->pty();
  }
  const auto started = std::chrono::steady_clock::now();
  SerialPort serial(port, o.target.empty() ? o.baud : 0U);
  PilLink link(serial, o.faults, o.resend_timeout_s, o.link_timeout_s);
  std::string board;
  pil::HelloReply hello;
  try {
    hello = link.hello(&board);
  } catch (const PilError& e) {
    throw PilError(std::string(e.what()) + (qemu ? "; QEMU: " + qemu->diagnostics() : std::string()));
  }
  if (hello.version_major != ADRC_VERSION_MAJOR || hello.version_minor != ADRC_VERSION_MINOR ||
      hello.version_patch != ADRC_VERSION_PATCH) {
    throw PilError("the image is of adrc " + std::to_string(hello.version_major) + "." +
                   std::to_string(hello.version_minor) + "." + std::to_string(hello.version_patch) +
                   ", this host of " ADRC_VERSION_STRING ": rebuild the image");
  }
  const pil::SetStatus installed = send_set(link, set.payload());
  if (installed.result != pil::SetResult::kInstalled) {
    throw PilError(std::string("the target refused the set: ") + to_string(installed.result) +
                   (installed.result == pil::SetResult::kRefused ? " (" + status_name(installed.adrc_status) + ")" : "") +
                   "; image set bytes " + std::to_string(installed.expected_bytes) + ", host " +
                   std::to_string(set.bytes.size()));
  }
  nlohmann::ordered_json foreign_json;
  if (!o.foreign.empty()) {
    pil::SetResult expect = pil::SetResult::kInstalled;
    const SetFrame f = foreign_set(set, o.foreign, s, &expect);
    const pil::SetStatus st = send_set(link, f.payload());
    foreign_json["defect"] = o.foreign;
    foreign_json["expected"] = to_string(expect);
    const nlohmann::ordered_json got = status_json(st);
    for (auto it = got.begin(); it != got.end(); ++it) foreign_json[it.key()] = it.value();
    foreign_json["refused_as_expected"] = st.result == expect;
  }

  TargetController target(link, s, q15, scaling);
  PilResult out;
  out.run = run_closed_loop_with(s, target);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.ticks = target.ticks;
  out.flags = target.flags;

  // Instructions per count: under QEMU -icount shift=0 one instruction is one
  // nanosecond, so a count at the core clock is 1e9 / Hz of them; minstret
  // counts instructions on any RISC-V. A board's DWT or SysTick counts cycles.
  double insn_per_count = std::nan("");
  if (hello.counter == pil::Counter::kMinstret) {
    insn_per_count = 1.0;
  } else if (qemu && hello.counter_hz != 0U) {
    insn_per_count = 1e9 / static_cast<double>(hello.counter_hz);
  }
  const auto& t = out.run.trajectory;
  double dy = 0.0, du = 0.0, sum = 0.0;
  std::uint32_t most = 0;
  std::size_t n_fault = 0, n_sat = 0, n_manual = 0, n_limited = 0;
  for (std::size_t k = 0; k < t.y.size(); ++k) {
    dy = std::max(dy, std::fabs(t.y[k] - reference.trajectory.y[k]));
    du = std::max(du, std::fabs(t.u[k] - reference.trajectory.u[k]));
    sum += out.ticks[k];
    most = std::max(most, out.ticks[k]);
    const std::uint8_t f = out.flags[k];
    n_fault += (f & pil::kFlagFault) != 0U;
    n_sat += (f & pil::kFlagSaturated) != 0U;
    n_manual += (f & pil::kFlagManual) != 0U;
    n_limited += (f & pil::kFlagLimited) != 0U;
    char cells[96];
    const double insn = static_cast<double>(out.ticks[k]) * insn_per_count;
    if (std::isfinite(insn)) {
      std::snprintf(cells, sizeof cells, ",%u,%.17g,%u", static_cast<unsigned>(out.ticks[k]), insn,
                    static_cast<unsigned>(f));
    } else {
      std::snprintf(cells, sizeof cells, ",%u,,%u", static_cast<unsigned>(out.ticks[k]), static_cast<unsigned>(f));
    }
    out.csv_cells.emplace_back(cells);
  }
  const double n = t.y.empty() ? 1.0 : static_cast<double>(t.y.size());
  const LinkStats& st = link.stats();
  nlohmann::ordered_json j;
  j["core"] = to_string(hello.core);
  j["board"] = board;
  if (!image.empty()) j["image"] = image;
  j["port"] = o.target.empty() ? o.port : "qemu pty " + port;
  j["controller"] = s.controller == ControllerKind::kAdrc ? "adrc" : s.controller == ControllerKind::kPidf ? "pidf" : "pidf-exact";
  j["order"] = s.design.order;
  j["arith"] = set.header.arith == pil::Arith::kFloat ? "float" : set.header.arith == pil::Arith::kQ15Standard ? "q15" : "q15-extended";
  j["set_bytes"] = set.bytes.size();
  j["ticks"] = t.y.size();
  j["frames_sent"] = st.frames_sent;
  j["frames_resent"] = st.frames_resent;
  j["crc_errors"] = st.crc_errors;
  j["error_frames"] = st.error_frames;
  j["timeouts"] = st.timeouts;
  j["corrupted"] = st.corrupted;
  j["dropped"] = st.dropped;
  j["max_abs_y_diff"] = dy;
  j["max_abs_u_diff"] = du;
  j["counter"] = to_string(hello.counter);
  j["counter_hz"] = hello.counter_hz;
  j["counter_overhead_ticks"] = hello.overhead_ticks;
  j["ticks_per_step_mean"] = rounded(sum / n, 3);
  j["ticks_per_step_max"] = most;
  if (std::isfinite(insn_per_count)) {
    j["insn_per_step_mean"] = rounded(sum / n * insn_per_count, 1);
    j["insn_per_step_max"] = rounded(most * insn_per_count, 1);
  } else {
    j["insn_per_step_mean"] = nullptr;  // cycles, not instructions: ticks_per_step_*
    j["insn_per_step_max"] = nullptr;
  }
  j["steps_fault"] = n_fault;
  j["steps_saturated"] = n_sat;
  j["steps_manual"] = n_manual;
  j["steps_limited"] = n_limited;
  j["set"] = status_json(installed);
  if (!foreign_json.is_null()) j["foreign_set"] = foreign_json;
  j["wall_time_s"] = rounded(wall_s, 3);
  out.summary = j;
  return out;
}

}  // namespace adrc::tools
