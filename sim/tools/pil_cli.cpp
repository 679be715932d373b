// The options of `adrc pil` (docs/pil.md): adrc sim's design, plant and run
// options (the same names, checks and RunSpec: CommandLine::run_spec_of)
// and the link's.
#include <string>

#include "adrc_tools/usage_error.hpp"
#include "cli_options.hpp"

namespace adrc::tools::cli {

void CommandLine::add_pil_subcommand() {
  pil_ = app_.add_subcommand("pil", "processor in the loop: the closed loop of adrc sim with the controller on a target "
                                    "(QEMU running the PIL image, or a board on a serial port); prints adrc sim's CSV "
                                    "plus the target's ticks per step, or a summary with --json (docs/pil.md)");
  CLI::App* sub = pil_;
  add_design_options(sub);
  add_number(sub, "--h", h_, "sample period (tick), s", Range::kPositive)->required();
  add_plant_options(sub);
  add_number(sub, "--r", r_, "reference step, applied from t = 0", Range::kAny)->required();
  add_number(sub, "--duration", duration_, "simulated time, s: ticks k = 0 .. round(duration / h)", Range::kPositive)
      ->required();
  add_number(sub, "--umin", umin_, "lower command limit, units of u (default: none)", Range::kAny);
  add_number(sub, "--umax", umax_, "upper command limit, units of u (default: none)", Range::kAny);
  add_number(sub, "--u-ff", u_ff_, "constant feed-forward added to the command from t = 0, units of u", Range::kAny);
  add_number(sub, "--rate", rate_, "rate limit of the command, units of u per second", Range::kPositive);
  add_choice(sub, "--controller", controller_,
             "adrc (adrc::Adrc / Q15Adrc; the default), pidf (adrc::Pidf / Q15Pidf), pidf-exact (adrc::PidfExact / "
             "Q15PidfExact)",
             {"adrc", "pidf", "pidf-exact"});
  add_choice(sub, "--arith", arith_, "float or q15 (the Q15 precision the design needs)", {"float", "q15"})->required();
  add_number(sub, "--y-scale", y_scale_, "Q15 full scale of y and r (q15 only; default as adrc sim)", Range::kPositive);
  add_number(sub, "--u-scale", u_scale_, "Q15 full scale of u (q15 only; default as adrc sim)", Range::kPositive);
  auto* noise = add_number(sub, "--noise", noise_, "measurement noise (standard deviation), units of y",
                           Range::kNonNegative);
  allowed_["--seed"] = "an integer >= 0";
  sub->add_option("--seed", seed_, "seed of the noise (default 1)")->type_name("N")->needs(noise);
  add_pair(sub, "--load-step", load_step_, "load disturbance V added to the plant input from time T, s",
           "T,V: a time >= 0 s and a finite value, separated by a comma");
  add_pair(sub, "--manual-until", manual_until_, "manual mode until time T with command U, then automatic",
           "T,U: a time >= 0 s and a finite command, separated by a comma");
  allowed_["--output"] = "a file name, or - for stdout";
  sub->add_option("-o,--output", output_, "write the CSV to this file instead of stdout")->type_name("FILE");
  sub->add_flag("--json", json_,
                "print a summary as one JSON object (core, ticks, frames resent, CRC errors, the largest differences "
                "from adrc sim in process, instructions per step) instead of the CSV (-o still writes it)");

  auto* target = add_choice(sub, "--target", pil_target_,
                            "run the PIL image of this preset's build under QEMU (-icount shift=0) on a pseudo-terminal",
                            {"m4f", "m0plus", "m3", "m7", "m33", "rv32"});
  allowed_["--image"] = "a PIL image (.elf)";
  sub->add_option("--image", pil_image_,
                  "the image for --target (default: build/<preset>/pil/adrc_pil_<board>.elf found above "
                  "this program or in the working directory)")
      ->type_name("FILE.elf")
      ->needs(target);
  allowed_["--qemu-dir"] = "a directory";
  sub->add_option("--qemu-dir", pil_qemu_dir_, "where qemu-system-arm / -riscv32 are (default: PATH)")
      ->type_name("DIR")
      ->needs(target);
  allowed_["--port"] = "a serial device, e.g. /dev/ttyACM0";
  auto* port = sub->add_option("--port", pil_port_, "talk to a board flashed with the PIL image on this serial port")
                   ->type_name("TTY");
  allowed_["--baud"] = "9600 ... 1000000 (default 115200)";
  sub->add_option("--baud", pil_baud_, "baud rate of --port (default 115200, the images' rate)")
      ->type_name("N")
      ->needs(port);
  target->excludes(port);
  port->excludes(target);
  allowed_["--corrupt-every"] = "an integer >= 0 (0: never)";
  sub->add_option("--corrupt-every", pil_corrupt_every_,
                  "damage every Nth frame sent or received here (one bit flipped: its CRC fails)")
      ->type_name("N");
  allowed_["--drop-every"] = "an integer >= 0 (0: never)";
  sub->add_option("--drop-every", pil_drop_every_, "drop every Nth frame sent or received here")->type_name("N");
  add_number(sub, "--resend-timeout", pil_resend_timeout_,
             "resend a request when its reply has not come within this time, s (default 0.05)", Range::kPositive);
  add_number(sub, "--link-timeout", pil_link_timeout_,
             "end the run with an error when no valid frame comes for this time, s (default 5)", Range::kPositive);
  add_choice(sub, "--foreign", pil_foreign_,
             "after installing the set, send a foreign one (wrong library version, wrong size, an unknown "
             "controller, or an extended-precision Q15 set for the standard-precision controller), report the "
             "target's refusal in the summary, then run",
             {"version", "size", "controller", "precision"});
  allowed_["--set-out"] = "a file name";
  sub->add_option("--set-out", pil_set_out_,
                  "write the set frame's payload (the header and the set's bytes, docs/pil.md) to this file and exit "
                  "without a target: for a host of one's own")
      ->type_name("FILE")
      ->excludes(target)
      ->excludes(port);
}

PilArgs CommandLine::pil_args() const {
  PilArgs a;
  PilOptions& o = a.options;
  o.spec = run_spec_of(pil_, &a.plant);
  if (pil_->count("--controller") == 0) o.spec.controller = ControllerKind::kAdrc;
  o.set_out = pil_set_out_;
  if (pil_->count("--target") == 0 && pil_->count("--port") == 0 && o.set_out.empty()) {
    throw UsageError("--target/--port", "missing (required); allowed: --target PRESET (QEMU) or --port TTY (a board)");
  }
  o.target = pil_target_;
  o.image = pil_image_;
  o.port = pil_port_;
  o.baud = pil_baud_;
  o.qemu_dir = pil_qemu_dir_;
  o.faults.corrupt_every = pil_corrupt_every_;
  o.faults.drop_every = pil_drop_every_;
  if (pil_corrupt_every_ == 1 || pil_drop_every_ == 1) {
    throw UsageError(pil_corrupt_every_ == 1 ? "--corrupt-every" : "--drop-every",
                     "1 damages every frame, so none gets through; allowed: 0 (never) or N >= 2");
  }
  o.resend_timeout_s = pil_resend_timeout_;
  o.link_timeout_s = pil_link_timeout_;
  if (!(pil_link_timeout_ > pil_resend_timeout_)) {
    throw UsageError("--link-timeout", "not above --resend-timeout; allowed: a link timeout longer than the resend timeout");
  }
  o.foreign = pil_foreign_;
  a.output = output_;
  a.json = json_;
  return a;
}

}  // namespace adrc::tools::cli
