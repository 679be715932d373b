// Steps an ADRC once and checks its first command: exits 0 on success.
#include <adrc/adrc.hpp>

int main() {
  adrc::Adrc1f ctrl;
  if (ctrl.configure(adrc::AdrcDesign{1, adrc::Seconds{1.0}, adrc::ObserverFactor{10.0}, adrc::InputGain{1.0}},
                     adrc::Seconds{0.001}) != adrc::Status::kOk)
    return 1;
  const float u = ctrl.step(1.0F, 0.0F);  // KP/b0 * (r - y) = 4
  return (u > 3.999F && u < 4.001F) ? 0 : 2;
}
