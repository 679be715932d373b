// Compile check (tests/core/CMakeLists.txt): Status is [[nodiscard]] as a
// type, so ignoring the status of any function that returns one -- the
// library's or the user's own -- is a warning (an error under -Werror).
// Built twice: as is it must compile; with ADRC_IGNORE_STATUS it must fail.
#include "adrc/adrc.hpp"

namespace {
// A user's own function: it is not marked [[nodiscard]]; the type is.
adrc::Status configure_loop(adrc::Adrc1f& c) {
  return c.configure(adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                     adrc::Seconds{1e-3});
}
}  // namespace

int main() {
  adrc::Adrc1f c;
#if defined(ADRC_IGNORE_STATUS)
  configure_loop(c);  // the status is dropped: must not compile quietly
#else
  if (configure_loop(c) != adrc::Status::kOk) return 1;
#endif
  return 0;
}
