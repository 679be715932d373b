/* compile_c_status_*: a C call whose adrc_status is dropped draws the
 * compiler's unused-result warning (ADRC_NODISCARD), an error under -Werror;
 * the same call with its status tested compiles. */
#include "adrc/adrc.h"

int configure(adrc_adrc1f* ctrl, const adrc_limits_f* limits);

int configure(adrc_adrc1f* ctrl, const adrc_limits_f* limits) {
#ifdef ADRC_IGNORE_STATUS
  adrc_adrc1f_set_limits(ctrl, limits); /* the status dropped */
  return 0;
#else
  return adrc_adrc1f_set_limits(ctrl, limits) == ADRC_STATUS_OK ? 0 : 1;
#endif
}
