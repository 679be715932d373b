/* Steps an ADRC through the C API once and checks its first command: exits
 * 0 on success. */
#include <adrc/adrc.h>
#include <stddef.h>

int main(void) {
  const adrc_design design = {1, 1.0, 10.0, 1.0};
  const adrc_limits_f none = adrc_limits_f_none(); /* no limits: never NULL */
  adrc_adrc1f ctrl;
  float u = 0.0F;
  if (adrc_adrc1f_init(&ctrl, &design, 0.001, &none) != ADRC_STATUS_OK) return 1;
  u = adrc_adrc1f_step(&ctrl, 1.0F, 0.0F); /* KP/b0 * (r - y) = 4 */
  return (u > 3.999F && u < 4.001F) ? 0 : 2;
}
