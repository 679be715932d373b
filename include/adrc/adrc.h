/* adrc/adrc.h: the C API (C99) of the adrc library, for C-only firmware
 * (STM32CubeMX projects, pico-sdk C projects). Link the CMake target adrc::c.
 *
 * Every controller of the C++ API the C API wraps is an opaque storage type
 * here, of the C++ object's exact size and alignment (checked by
 * static_assert in src/adrc_c.cpp; sizes per core: docs/c-api.md):
 *
 *   type             C++ object              command, measurement
 *   adrc_adrc1f      adrc::Adrc<float, 1>    float, engineering units
 *   adrc_adrc2f      adrc::Adrc<float, 2>
 *   adrc_pidf1f      adrc::Pidf<float, 1>
 *   adrc_pidf2f      adrc::Pidf<float, 2>
 *   adrc_q15adrc1    adrc::Q15Adrc<1>        int16_t, raw Q15 of full scale
 *   adrc_q15adrc2    adrc::Q15Adrc<2>
 *   adrc_q15pidf1    adrc::Q15Pidf<1>
 *   adrc_q15pidf2    adrc::Q15Pidf<2>
 *   adrc_q15adrc1x ... adrc_q15pidf2x   the same of Q15Precision::kExtended
 *
 * and each has a coefficient set, <type>_set (adrc::Designed<Coefficients>:
 * a status and the coefficients), which <type>_design*() fill (in double,
 * once, at start-up: not in the tick) and <type>_init_from_set() (start-up,
 * resets the state) or <type>_apply() (at run time: bumpless, O(1), no
 * double arithmetic) install. A set is plain bytes: it can be copied with
 * memcpy or '=', kept in flash, and designed in main for a tick interrupt.
 *
 * Rules, as in the C++ API (docs/controllers.md): call an init function
 * before any other function of a controller; step() may run in an interrupt,
 * but nothing that changes a controller (init, apply, set_limits, set_manual,
 * set_automatic, set_applied_command, clear_*) may run concurrently with its
 * step(). No function allocates, none blocks; step() has bounded time.
 * A function that returns adrc_status changes nothing on an error: not the
 * controller (init included: a running controller keeps running as it was),
 * not the set it was to fill (design). It refuses a NULL pointer with
 * ADRC_STATUS_NULL_POINTER (no limits: adrc_limits_f_none(),
 * adrc_limits_d_none(); default PIDF options: adrc_pidf_options_default()),
 * an anti-windup mode outside adrc_anti_windup with
 * ADRC_STATUS_INVALID_ANTI_WINDUP, and a set designed by a library of
 * another set layout with ADRC_STATUS_SET_VERSION_MISMATCH. The functions
 * that return no status (step, set_manual, ...) take a controller that an
 * init accepted, never NULL: do not step a controller whose init failed.
 */
#ifndef ADRC_ADRC_H
#define ADRC_ADRC_H

#include <stdbool.h>
#include <stdint.h>

#include "adrc/version.h"

/* ADRC_NODISCARD: every function that returns an adrc_status is marked so
 * that a call which ignores the status draws the compiler's warning (GCC,
 * Clang: -Wunused-result, on by default; -Werror makes it an error). GCC
 * warns even for a cast to (void): test the status instead. Empty for
 * other compilers. (NOLINT: a C header's attribute macro.) */
#if defined(__GNUC__) || defined(__clang__)
#define ADRC_NODISCARD __attribute__((warn_unused_result)) /* NOLINT(cppcoreguidelines-macro-usage) */
#else
#define ADRC_NODISCARD /* NOLINT(cppcoreguidelines-macro-usage) */
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- Status codes: adrc::Status, value for value ------------------------- */

/** The result of a design, init or apply (docs/reliability.md has the table). */
typedef enum adrc_status {
  ADRC_STATUS_OK = 0,
  ADRC_STATUS_INVALID_ORDER,                 /**< order other than 1 or 2 */
  ADRC_STATUS_INVALID_SETTLING_TIME,         /**< settling time non-finite or <= 0 */
  ADRC_STATUS_INVALID_OBSERVER_FACTOR,       /**< observer factor g non-finite or <= 0 */
  ADRC_STATUS_INVALID_B0,                    /**< b0 zero or non-finite */
  ADRC_STATUS_INVALID_SAMPLE_PERIOD,         /**< sample period non-finite or <= 0 */
  ADRC_STATUS_SAMPLE_PERIOD_TOO_LARGE,       /**< wc h or wo h beyond the bound of docs/theory.md */
  ADRC_STATUS_INVALID_LIMITS,                /**< u_min >= u_max, or a NaN limit */
  ADRC_STATUS_INVALID_RATE_LIMIT,            /**< rate limit NaN or <= 0 (infinity: off) */
  ADRC_STATUS_INVALID_GAIN,                  /**< a raw PIDF gain non-finite, or b < 0 */
  ADRC_STATUS_INVALID_FILTER,                /**< a raw PIDF Tf or d non-finite or <= 0 */
  ADRC_STATUS_INVALID_SCALE,                 /**< a Q15 full scale non-finite or <= 0 */
  ADRC_STATUS_Q15_COEFFICIENT_UNDERFLOW,     /**< a Q15 coefficient too small for its format */
  ADRC_STATUS_Q15_COEFFICIENT_OVERFLOW,      /**< a Q15 coefficient too large for its format */
  ADRC_STATUS_Q15_STATE_OVERFLOW,            /**< a Q15 state could overflow within full scale */
  ADRC_STATUS_COEFFICIENT_OVERFLOW,          /**< a float coefficient not finite in float */
  ADRC_STATUS_ORDER_MISMATCH,                /**< the design's order is not the controller's */
  ADRC_STATUS_EXACT_REFERENCE_NEEDS_ORDER1,  /**< (not reachable from the C API) */
  ADRC_STATUS_MIXED_GAIN_SIGNS,              /**< PIDF gains kp, ki, kd not all of one sign */
  ADRC_STATUS_REFERENCE_GAINS_REQUIRED,      /**< (not reachable from the C API) */
  ADRC_STATUS_LIMIT_BEYOND_FULL_SCALE,       /**< a finite Q15 limit outside +-1 full scale of U */
  ADRC_STATUS_RATE_LIMIT_TOO_SMALL,          /**< a Q15 rate limit below one unit of the command per tick */
  ADRC_STATUS_INVALID_TICK_PERIOD,           /**< (tick loop: not part of the C API) */
  ADRC_STATUS_INVALID_COUNTER_MASK,          /**< (tick loop) */
  ADRC_STATUS_TICK_PERIOD_TOO_LONG,          /**< (tick loop) */
  ADRC_STATUS_INVALID_COUNTER_FREQUENCY,     /**< (tick loop) */
  ADRC_STATUS_TICK_PERIOD_MISMATCH,          /**< (tick loop) */
  ADRC_STATUS_Q15_SAMPLE_RATE_TOO_HIGH,      /**< wo h below the Q15 floor 1e-3 */
  ADRC_STATUS_INVALID_TRACKING_TIME,         /**< anti-windup tracking time NaN, < 0, or in (0, h) */
  ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION,  /**< an order-2 Q15 ADRC set that needs the extended precision */
  ADRC_STATUS_INVALID_ANTI_WINDUP,           /**< an anti-windup mode outside adrc_anti_windup */
  ADRC_STATUS_INVALID_DELAY_COMPENSATION,    /**< (C++ DelayAwareAdrc) a delay compensation beyond its capacity */
  ADRC_STATUS_NOT_A_SET = 100,              /**< C API only: init_from_set / apply given a set that no
                                                  design function filled (e.g. zero-initialised) */
  ADRC_STATUS_NULL_POINTER = 101,           /**< C API only: a NULL pointer where a value is required
                                                  (no limits: adrc_limits_f_none(), adrc_limits_d_none()) */
  ADRC_STATUS_SET_VERSION_MISMATCH = 102    /**< C API only: a set designed by a library of another set
                                                  layout (ADRC_SET_LAYOUT_VERSION): design it again */
} adrc_status;

/** A short, stable English description of a status (static storage, never NULL). */
const char* adrc_status_string(adrc_status status);

/* ---- Designs, limits, options -------------------------------------------- */

/** Bandwidth tuning (adrc::AdrcDesign). */
typedef struct adrc_design {
  int order;               /**< 1 or 2, and the controller's order */
  double settling_time_s;  /**< desired 2 % settling time of the closed loop, s, > 0 */
  double observer_factor;  /**< g: observer poles g times faster than the loop, > 0 (10 is usual) */
  double b0;               /**< input gain of the model y^(n) = f + b0 u, non-zero */
} adrc_design;

/** Raw PI / PID gains with set-point weight and measurement filter (adrc::PidfGains):
 *  u = kp (b r - yf) + ki int(r - yf) dt - kd yf'. */
typedef struct adrc_pidf_gains {
  double kp;    /**< units of u per unit of y */
  double ki;    /**< per second */
  double kd;    /**< seconds (order 2; 0 for order 1) */
  double tf_s;  /**< filter time constant, s, > 0 */
  double d;     /**< filter damping (order 2), > 0 */
  double b;     /**< set-point weight on the proportional term, >= 0 */
} adrc_pidf_gains;

/** Command limits of a float controller, units of u (adrc::OutputLimits<float>).
 *  Infinities switch a limit off: adrc_limits_f_none(). */
typedef struct adrc_limits_f {
  float u_min;       /**< lowest command */
  float u_max;       /**< highest command, > u_min */
  float rate_per_s;  /**< largest |du/dt|, units of u per second, > 0 */
} adrc_limits_f;

/** Command limits of a Q15 controller, engineering units of u (adrc::OutputLimits<double>);
 *  a finite bound must lie within +-u_full_scale. Infinities: adrc_limits_d_none(). */
typedef struct adrc_limits_d {
  double u_min;
  double u_max;
  double rate_per_s;
} adrc_limits_d;

/** Q15 full-scale ranges: Q15 1.0 stands for this many engineering units (adrc::Q15Scaling). */
typedef struct adrc_q15_scaling {
  double y_full_scale;  /**< measurement and reference, > 0 */
  double u_full_scale;  /**< command, > 0 */
} adrc_q15_scaling;

/** What a PIDF's integrator does while the command is limited (adrc::AntiWindup). */
typedef enum adrc_anti_windup {
  ADRC_ANTI_WINDUP_TRACKING = 0,  /**< back-calculation with tracking time Tt (the default) */
  ADRC_ANTI_WINDUP_CLAMPING = 1,  /**< conditional integration */
  ADRC_ANTI_WINDUP_NONE = 2       /**< no protection (comparisons only) */
} adrc_anti_windup;

/** PIDF options (adrc::PidfOptions; the exact reference path is C++ only).
 *  adrc_pidf_options_default(): no limits, tracking with the default time. */
typedef struct adrc_pidf_options_f {
  adrc_limits_f limits;
  adrc_anti_windup anti_windup;
  double tracking_time_s;  /**< kTracking's Tt, s, >= h; 0: the default (the ADRC's own from a design) */
} adrc_pidf_options_f;

/** Limits that impose nothing (u_min = -inf, u_max = +inf, rate = +inf). */
adrc_limits_f adrc_limits_f_none(void);
adrc_limits_d adrc_limits_d_none(void);
adrc_pidf_options_f adrc_pidf_options_default(void);

/* ---- Opaque storage -------------------------------------------------------
 * Sizes in bytes, the same on the host (x86-64), Cortex-M4F and Cortex-M0+
 * (src/adrc_c.cpp's static_asserts hold them to the C++ objects in every
 * build of adrc::c). Do not touch the members. */
/* C has no constexpr: the sizes are macros (for clang-tidy's C++ checks:)
 * NOLINTBEGIN(cppcoreguidelines-macro-usage) */
#define ADRC_ADRC1F_SIZE 92
#define ADRC_ADRC2F_SIZE 116
#define ADRC_PIDF1F_SIZE 116
#define ADRC_PIDF2F_SIZE 152
#define ADRC_Q15ADRC1_SIZE 52
#define ADRC_Q15ADRC2_SIZE 68
#define ADRC_Q15PIDF1_SIZE 64
#define ADRC_Q15PIDF2_SIZE 108
#define ADRC_ADRC1F_SET_SIZE 44
#define ADRC_ADRC2F_SET_SIZE 60
#define ADRC_PIDF1F_SET_SIZE 76
#define ADRC_PIDF2F_SET_SIZE 92
#define ADRC_Q15ADRC1X_SIZE 64
#define ADRC_Q15ADRC2X_SIZE 88
#define ADRC_Q15PIDF1X_SIZE 80
#define ADRC_Q15PIDF2X_SIZE 120
#define ADRC_Q15ADRC_SET_SIZE 44 /* adrc_q15adrc1_set and adrc_q15adrc2_set */
#define ADRC_Q15PIDF_SET_SIZE 80 /* adrc_q15pidf1_set and adrc_q15pidf2_set */
#define ADRC_Q15_LIMITS_SIZE 12  /* adrc_q15_limits */

/* ADRC_STORAGE_(name, size, alignment type): a struct of exactly `size`
 * bytes aligned as the C++ object (the union's second member). */
#define ADRC_STORAGE_(name, size, align_type) \
  typedef struct name {                      \
    union {                                  \
      unsigned char bytes[size];             \
      align_type align;                      \
    } opaque_;                               \
  } name

ADRC_STORAGE_(adrc_adrc1f, ADRC_ADRC1F_SIZE, float);
ADRC_STORAGE_(adrc_adrc2f, ADRC_ADRC2F_SIZE, float);
ADRC_STORAGE_(adrc_pidf1f, ADRC_PIDF1F_SIZE, float);
ADRC_STORAGE_(adrc_pidf2f, ADRC_PIDF2F_SIZE, float);
ADRC_STORAGE_(adrc_q15adrc1, ADRC_Q15ADRC1_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15adrc2, ADRC_Q15ADRC2_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15pidf1, ADRC_Q15PIDF1_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15pidf2, ADRC_Q15PIDF2_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15adrc1x, ADRC_Q15ADRC1X_SIZE, int64_t);
ADRC_STORAGE_(adrc_q15adrc2x, ADRC_Q15ADRC2X_SIZE, int64_t);
ADRC_STORAGE_(adrc_q15pidf1x, ADRC_Q15PIDF1X_SIZE, int64_t);
ADRC_STORAGE_(adrc_q15pidf2x, ADRC_Q15PIDF2X_SIZE, int64_t);
ADRC_STORAGE_(adrc_adrc1f_set, ADRC_ADRC1F_SET_SIZE, float);
ADRC_STORAGE_(adrc_adrc2f_set, ADRC_ADRC2F_SET_SIZE, float);
ADRC_STORAGE_(adrc_pidf1f_set, ADRC_PIDF1F_SET_SIZE, float);
ADRC_STORAGE_(adrc_pidf2f_set, ADRC_PIDF2F_SET_SIZE, float);
ADRC_STORAGE_(adrc_q15adrc1_set, ADRC_Q15ADRC_SET_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15adrc2_set, ADRC_Q15ADRC_SET_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15pidf1_set, ADRC_Q15PIDF_SET_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15pidf2_set, ADRC_Q15PIDF_SET_SIZE, int32_t);
ADRC_STORAGE_(adrc_q15_limits, ADRC_Q15_LIMITS_SIZE, int32_t);
/* The extended-precision controllers take the same sets. */
typedef adrc_q15adrc1_set adrc_q15adrc1x_set;
typedef adrc_q15adrc2_set adrc_q15adrc2x_set;
typedef adrc_q15pidf1_set adrc_q15pidf1x_set;
typedef adrc_q15pidf2_set adrc_q15pidf2x_set;
/* NOLINTEND(cppcoreguidelines-macro-usage) */

/* ---- Float controllers ----------------------------------------------------
 * For each of adrc_adrc1f, adrc_adrc2f, adrc_pidf1f, adrc_pidf2f (shown for
 * X = adrc_adrc1f):
 *
 *   X_design(set, design, h, limits)   fill a set; returns its status (on an error the set is untouched)
 *   X_init(ctrl, design, h, limits)    design + init_from_set
 *   X_init_from_set(ctrl, set)         install the set, reset the state (start-up)
 *   X_apply(ctrl, set)                 install the set while running: bumpless, O(1)
 *   X_step(ctrl, r, y)                 one tick: the applied (limited) command
 *   X_step_ff(ctrl, r, y, u_ff)        the same with feed-forward u_ff added before limiting
 *   X_set_limits(ctrl, limits)         new limits, the state kept
 *   X_set_manual(ctrl, u)              manual mode: step() applies u (limited) and tracks
 *   X_set_automatic(ctrl)              back to automatic, continuing from the manual command
 *   X_is_manual(ctrl)
 *   X_set_applied_command(ctrl, u)     the command really applied (an external limit)
 *   X_applied_command(ctrl)            the last applied command
 *   X_fault(ctrl), X_clear_fault(ctrl) sticky flag: a NaN or infinite input, which
 *                                      leaves the state untouched and returns the last command
 *
 * The PIDFs take adrc_pidf_options_f (adrc_pidf_options_default()) instead of limits, and have X_design_gains / X_init_gains from raw gains. */

ADRC_NODISCARD adrc_status adrc_adrc1f_design(adrc_adrc1f_set* set, const adrc_design* design, double sample_period_s,
                                              const adrc_limits_f* limits);
ADRC_NODISCARD adrc_status adrc_adrc1f_init(adrc_adrc1f* ctrl, const adrc_design* design, double sample_period_s,
                                            const adrc_limits_f* limits);
ADRC_NODISCARD adrc_status adrc_adrc1f_init_from_set(adrc_adrc1f* ctrl, const adrc_adrc1f_set* set);
ADRC_NODISCARD adrc_status adrc_adrc1f_apply(adrc_adrc1f* ctrl, const adrc_adrc1f_set* set);
float adrc_adrc1f_step(adrc_adrc1f* ctrl, float r, float y);
float adrc_adrc1f_step_ff(adrc_adrc1f* ctrl, float r, float y, float u_ff);
ADRC_NODISCARD adrc_status adrc_adrc1f_set_limits(adrc_adrc1f* ctrl, const adrc_limits_f* limits);
void adrc_adrc1f_set_manual(adrc_adrc1f* ctrl, float u_manual);
void adrc_adrc1f_set_automatic(adrc_adrc1f* ctrl);
bool adrc_adrc1f_is_manual(const adrc_adrc1f* ctrl);
void adrc_adrc1f_set_applied_command(adrc_adrc1f* ctrl, float u_applied);
float adrc_adrc1f_applied_command(const adrc_adrc1f* ctrl);
bool adrc_adrc1f_fault(const adrc_adrc1f* ctrl);
void adrc_adrc1f_clear_fault(adrc_adrc1f* ctrl);

ADRC_NODISCARD adrc_status adrc_adrc2f_design(adrc_adrc2f_set* set, const adrc_design* design, double sample_period_s,
                                              const adrc_limits_f* limits);
ADRC_NODISCARD adrc_status adrc_adrc2f_init(adrc_adrc2f* ctrl, const adrc_design* design, double sample_period_s,
                                            const adrc_limits_f* limits);
ADRC_NODISCARD adrc_status adrc_adrc2f_init_from_set(adrc_adrc2f* ctrl, const adrc_adrc2f_set* set);
ADRC_NODISCARD adrc_status adrc_adrc2f_apply(adrc_adrc2f* ctrl, const adrc_adrc2f_set* set);
float adrc_adrc2f_step(adrc_adrc2f* ctrl, float r, float y);
float adrc_adrc2f_step_ff(adrc_adrc2f* ctrl, float r, float y, float u_ff);
ADRC_NODISCARD adrc_status adrc_adrc2f_set_limits(adrc_adrc2f* ctrl, const adrc_limits_f* limits);
void adrc_adrc2f_set_manual(adrc_adrc2f* ctrl, float u_manual);
void adrc_adrc2f_set_automatic(adrc_adrc2f* ctrl);
bool adrc_adrc2f_is_manual(const adrc_adrc2f* ctrl);
void adrc_adrc2f_set_applied_command(adrc_adrc2f* ctrl, float u_applied);
float adrc_adrc2f_applied_command(const adrc_adrc2f* ctrl);
bool adrc_adrc2f_fault(const adrc_adrc2f* ctrl);
void adrc_adrc2f_clear_fault(adrc_adrc2f* ctrl);

ADRC_NODISCARD adrc_status adrc_pidf1f_design(adrc_pidf1f_set* set, const adrc_design* design, double sample_period_s,
                                              const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf1f_design_gains(adrc_pidf1f_set* set, const adrc_pidf_gains* gains, double sample_period_s,
                                                    const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf1f_init(adrc_pidf1f* ctrl, const adrc_design* design, double sample_period_s,
                                            const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf1f_init_gains(adrc_pidf1f* ctrl, const adrc_pidf_gains* gains, double sample_period_s,
                                                  const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf1f_init_from_set(adrc_pidf1f* ctrl, const adrc_pidf1f_set* set);
ADRC_NODISCARD adrc_status adrc_pidf1f_apply(adrc_pidf1f* ctrl, const adrc_pidf1f_set* set);
float adrc_pidf1f_step(adrc_pidf1f* ctrl, float r, float y);
float adrc_pidf1f_step_ff(adrc_pidf1f* ctrl, float r, float y, float u_ff);
ADRC_NODISCARD adrc_status adrc_pidf1f_set_limits(adrc_pidf1f* ctrl, const adrc_limits_f* limits);
void adrc_pidf1f_set_manual(adrc_pidf1f* ctrl, float u_manual);
void adrc_pidf1f_set_automatic(adrc_pidf1f* ctrl);
bool adrc_pidf1f_is_manual(const adrc_pidf1f* ctrl);
void adrc_pidf1f_set_applied_command(adrc_pidf1f* ctrl, float u_applied);
float adrc_pidf1f_applied_command(const adrc_pidf1f* ctrl);
bool adrc_pidf1f_fault(const adrc_pidf1f* ctrl);
void adrc_pidf1f_clear_fault(adrc_pidf1f* ctrl);

ADRC_NODISCARD adrc_status adrc_pidf2f_design(adrc_pidf2f_set* set, const adrc_design* design, double sample_period_s,
                                              const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf2f_design_gains(adrc_pidf2f_set* set, const adrc_pidf_gains* gains, double sample_period_s,
                                                    const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf2f_init(adrc_pidf2f* ctrl, const adrc_design* design, double sample_period_s,
                                            const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf2f_init_gains(adrc_pidf2f* ctrl, const adrc_pidf_gains* gains, double sample_period_s,
                                                  const adrc_pidf_options_f* options);
ADRC_NODISCARD adrc_status adrc_pidf2f_init_from_set(adrc_pidf2f* ctrl, const adrc_pidf2f_set* set);
ADRC_NODISCARD adrc_status adrc_pidf2f_apply(adrc_pidf2f* ctrl, const adrc_pidf2f_set* set);
float adrc_pidf2f_step(adrc_pidf2f* ctrl, float r, float y);
float adrc_pidf2f_step_ff(adrc_pidf2f* ctrl, float r, float y, float u_ff);
ADRC_NODISCARD adrc_status adrc_pidf2f_set_limits(adrc_pidf2f* ctrl, const adrc_limits_f* limits);
void adrc_pidf2f_set_manual(adrc_pidf2f* ctrl, float u_manual);
void adrc_pidf2f_set_automatic(adrc_pidf2f* ctrl);
bool adrc_pidf2f_is_manual(const adrc_pidf2f* ctrl);
void adrc_pidf2f_set_applied_command(adrc_pidf2f* ctrl, float u_applied);
float adrc_pidf2f_applied_command(const adrc_pidf2f* ctrl);
bool adrc_pidf2f_fault(const adrc_pidf2f* ctrl);
void adrc_pidf2f_clear_fault(adrc_pidf2f* ctrl);

/* ---- Q15 controllers ------------------------------------------------------
 * r, y, u_ff and the command are raw Q15 (int16_t: value / full scale *
 * 32768). For each of adrc_q15adrc1, adrc_q15adrc2, adrc_q15pidf1,
 * adrc_q15pidf2 the float functions above, with the scaling and the limits
 * (engineering units; none: adrc_limits_d_none()) in the design, with set_limits taking
 * limits designed beforehand (adrc_q15_limits_design: double arithmetic, in
 * start-up code; X_set_limits then installs them in O(1) with integers only),
 * and without the fault flag (a Q15 input cannot be NaN). Instead:
 *
 *   X_saturated(ctrl), X_clear_saturation(ctrl)   sticky flag: an internal state
 *       saturated to its range since init or the last clear (docs/fixed-point.md)
 *
 * The PIDFs take the anti-windup mode (tracking with the default time, or
 * clamping, or none) after the limits. */

/** Limits for X_set_limits of the Q15 controllers (adrc::design_q15_limits):
 *  limits in engineering units (none: adrc_limits_d_none()), the controller's scaling and
 *  sample period. Returns the status; on an error `out` is left as it was. */
ADRC_NODISCARD adrc_status adrc_q15_limits_design(adrc_q15_limits* out, const adrc_limits_d* limits,
                                                  const adrc_q15_scaling* scaling, double sample_period_s);

ADRC_NODISCARD adrc_status adrc_q15adrc1_design(adrc_q15adrc1_set* set, const adrc_design* design, double sample_period_s,
                                                const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc1_init(adrc_q15adrc1* ctrl, const adrc_design* design, double sample_period_s,
                                              const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc1_init_from_set(adrc_q15adrc1* ctrl, const adrc_q15adrc1_set* set);
ADRC_NODISCARD adrc_status adrc_q15adrc1_apply(adrc_q15adrc1* ctrl, const adrc_q15adrc1_set* set);
int16_t adrc_q15adrc1_step(adrc_q15adrc1* ctrl, int16_t r, int16_t y);
int16_t adrc_q15adrc1_step_ff(adrc_q15adrc1* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15adrc1_set_manual(adrc_q15adrc1* ctrl, int16_t u_manual);
void adrc_q15adrc1_set_automatic(adrc_q15adrc1* ctrl);
bool adrc_q15adrc1_is_manual(const adrc_q15adrc1* ctrl);
void adrc_q15adrc1_set_applied_command(adrc_q15adrc1* ctrl, int16_t u_applied);
int16_t adrc_q15adrc1_applied_command(const adrc_q15adrc1* ctrl);
bool adrc_q15adrc1_saturated(const adrc_q15adrc1* ctrl);
void adrc_q15adrc1_clear_saturation(adrc_q15adrc1* ctrl);
ADRC_NODISCARD adrc_status adrc_q15adrc1_set_limits(adrc_q15adrc1* ctrl, const adrc_q15_limits* limits);

ADRC_NODISCARD adrc_status adrc_q15adrc2_design(adrc_q15adrc2_set* set, const adrc_design* design, double sample_period_s,
                                                const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc2_init(adrc_q15adrc2* ctrl, const adrc_design* design, double sample_period_s,
                                              const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc2_init_from_set(adrc_q15adrc2* ctrl, const adrc_q15adrc2_set* set);
ADRC_NODISCARD adrc_status adrc_q15adrc2_apply(adrc_q15adrc2* ctrl, const adrc_q15adrc2_set* set);
int16_t adrc_q15adrc2_step(adrc_q15adrc2* ctrl, int16_t r, int16_t y);
int16_t adrc_q15adrc2_step_ff(adrc_q15adrc2* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15adrc2_set_manual(adrc_q15adrc2* ctrl, int16_t u_manual);
void adrc_q15adrc2_set_automatic(adrc_q15adrc2* ctrl);
bool adrc_q15adrc2_is_manual(const adrc_q15adrc2* ctrl);
void adrc_q15adrc2_set_applied_command(adrc_q15adrc2* ctrl, int16_t u_applied);
int16_t adrc_q15adrc2_applied_command(const adrc_q15adrc2* ctrl);
bool adrc_q15adrc2_saturated(const adrc_q15adrc2* ctrl);
void adrc_q15adrc2_clear_saturation(adrc_q15adrc2* ctrl);
ADRC_NODISCARD adrc_status adrc_q15adrc2_set_limits(adrc_q15adrc2* ctrl, const adrc_q15_limits* limits);

ADRC_NODISCARD adrc_status adrc_q15pidf1_design(adrc_q15pidf1_set* set, const adrc_design* design, double sample_period_s,
                                                const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1_design_gains(adrc_q15pidf1_set* set, const adrc_pidf_gains* gains, double sample_period_s,
                                                      const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                      adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1_init(adrc_q15pidf1* ctrl, const adrc_design* design, double sample_period_s,
                                              const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                              adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1_init_gains(adrc_q15pidf1* ctrl, const adrc_pidf_gains* gains, double sample_period_s,
                                                    const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                    adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1_init_from_set(adrc_q15pidf1* ctrl, const adrc_q15pidf1_set* set);
ADRC_NODISCARD adrc_status adrc_q15pidf1_apply(adrc_q15pidf1* ctrl, const adrc_q15pidf1_set* set);
int16_t adrc_q15pidf1_step(adrc_q15pidf1* ctrl, int16_t r, int16_t y);
int16_t adrc_q15pidf1_step_ff(adrc_q15pidf1* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15pidf1_set_manual(adrc_q15pidf1* ctrl, int16_t u_manual);
void adrc_q15pidf1_set_automatic(adrc_q15pidf1* ctrl);
bool adrc_q15pidf1_is_manual(const adrc_q15pidf1* ctrl);
void adrc_q15pidf1_set_applied_command(adrc_q15pidf1* ctrl, int16_t u_applied);
int16_t adrc_q15pidf1_applied_command(const adrc_q15pidf1* ctrl);
bool adrc_q15pidf1_saturated(const adrc_q15pidf1* ctrl);
void adrc_q15pidf1_clear_saturation(adrc_q15pidf1* ctrl);
ADRC_NODISCARD adrc_status adrc_q15pidf1_set_limits(adrc_q15pidf1* ctrl, const adrc_q15_limits* limits);

ADRC_NODISCARD adrc_status adrc_q15pidf2_design(adrc_q15pidf2_set* set, const adrc_design* design, double sample_period_s,
                                                const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2_design_gains(adrc_q15pidf2_set* set, const adrc_pidf_gains* gains, double sample_period_s,
                                                      const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                      adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2_init(adrc_q15pidf2* ctrl, const adrc_design* design, double sample_period_s,
                                              const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                              adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2_init_gains(adrc_q15pidf2* ctrl, const adrc_pidf_gains* gains, double sample_period_s,
                                                    const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                    adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2_init_from_set(adrc_q15pidf2* ctrl, const adrc_q15pidf2_set* set);
ADRC_NODISCARD adrc_status adrc_q15pidf2_apply(adrc_q15pidf2* ctrl, const adrc_q15pidf2_set* set);
int16_t adrc_q15pidf2_step(adrc_q15pidf2* ctrl, int16_t r, int16_t y);
int16_t adrc_q15pidf2_step_ff(adrc_q15pidf2* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15pidf2_set_manual(adrc_q15pidf2* ctrl, int16_t u_manual);
void adrc_q15pidf2_set_automatic(adrc_q15pidf2* ctrl);
bool adrc_q15pidf2_is_manual(const adrc_q15pidf2* ctrl);
void adrc_q15pidf2_set_applied_command(adrc_q15pidf2* ctrl, int16_t u_applied);
int16_t adrc_q15pidf2_applied_command(const adrc_q15pidf2* ctrl);
bool adrc_q15pidf2_saturated(const adrc_q15pidf2* ctrl);
void adrc_q15pidf2_clear_saturation(adrc_q15pidf2* ctrl);
ADRC_NODISCARD adrc_status adrc_q15pidf2_set_limits(adrc_q15pidf2* ctrl, const adrc_q15_limits* limits);

/* ---- Q15 controllers of the extended precision ----------------------------
 * adrc_q15adrc1x, adrc_q15adrc2x, adrc_q15pidf1x, adrc_q15pidf2x are
 * adrc::Q15Adrc<N, Q15Precision::kExtended> and adrc::Q15Pidf<N, ...>: 64-bit
 * states and sums, for the sets a design marks extended (a high sample rate,
 * or gains the standard 32-bit word cannot hold; docs/fixed-point.md). The
 * standard types refuse such a set with ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION;
 * the extended ones take every set. X_set_extended(set) says which a set
 * needs. The functions are those of the standard types above, with the
 * same arguments. */
bool adrc_q15adrc1_set_extended(const adrc_q15adrc1_set* set);
bool adrc_q15adrc2_set_extended(const adrc_q15adrc2_set* set);
bool adrc_q15pidf1_set_extended(const adrc_q15pidf1_set* set);
bool adrc_q15pidf2_set_extended(const adrc_q15pidf2_set* set);

ADRC_NODISCARD adrc_status adrc_q15adrc1x_design(adrc_q15adrc1x_set* set, const adrc_design* design, double sample_period_s,
                                                 const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc1x_init(adrc_q15adrc1x* ctrl, const adrc_design* design, double sample_period_s,
                                               const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc1x_init_from_set(adrc_q15adrc1x* ctrl, const adrc_q15adrc1x_set* set);
ADRC_NODISCARD adrc_status adrc_q15adrc1x_apply(adrc_q15adrc1x* ctrl, const adrc_q15adrc1x_set* set);
int16_t adrc_q15adrc1x_step(adrc_q15adrc1x* ctrl, int16_t r, int16_t y);
int16_t adrc_q15adrc1x_step_ff(adrc_q15adrc1x* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15adrc1x_set_manual(adrc_q15adrc1x* ctrl, int16_t u_manual);
void adrc_q15adrc1x_set_automatic(adrc_q15adrc1x* ctrl);
bool adrc_q15adrc1x_is_manual(const adrc_q15adrc1x* ctrl);
void adrc_q15adrc1x_set_applied_command(adrc_q15adrc1x* ctrl, int16_t u_applied);
int16_t adrc_q15adrc1x_applied_command(const adrc_q15adrc1x* ctrl);
bool adrc_q15adrc1x_saturated(const adrc_q15adrc1x* ctrl);
void adrc_q15adrc1x_clear_saturation(adrc_q15adrc1x* ctrl);
ADRC_NODISCARD adrc_status adrc_q15adrc1x_set_limits(adrc_q15adrc1x* ctrl, const adrc_q15_limits* limits);

ADRC_NODISCARD adrc_status adrc_q15adrc2x_design(adrc_q15adrc2x_set* set, const adrc_design* design, double sample_period_s,
                                                 const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc2x_init(adrc_q15adrc2x* ctrl, const adrc_design* design, double sample_period_s,
                                               const adrc_q15_scaling* scaling, const adrc_limits_d* limits);
ADRC_NODISCARD adrc_status adrc_q15adrc2x_init_from_set(adrc_q15adrc2x* ctrl, const adrc_q15adrc2x_set* set);
ADRC_NODISCARD adrc_status adrc_q15adrc2x_apply(adrc_q15adrc2x* ctrl, const adrc_q15adrc2x_set* set);
int16_t adrc_q15adrc2x_step(adrc_q15adrc2x* ctrl, int16_t r, int16_t y);
int16_t adrc_q15adrc2x_step_ff(adrc_q15adrc2x* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15adrc2x_set_manual(adrc_q15adrc2x* ctrl, int16_t u_manual);
void adrc_q15adrc2x_set_automatic(adrc_q15adrc2x* ctrl);
bool adrc_q15adrc2x_is_manual(const adrc_q15adrc2x* ctrl);
void adrc_q15adrc2x_set_applied_command(adrc_q15adrc2x* ctrl, int16_t u_applied);
int16_t adrc_q15adrc2x_applied_command(const adrc_q15adrc2x* ctrl);
bool adrc_q15adrc2x_saturated(const adrc_q15adrc2x* ctrl);
void adrc_q15adrc2x_clear_saturation(adrc_q15adrc2x* ctrl);
ADRC_NODISCARD adrc_status adrc_q15adrc2x_set_limits(adrc_q15adrc2x* ctrl, const adrc_q15_limits* limits);

ADRC_NODISCARD adrc_status adrc_q15pidf1x_design(adrc_q15pidf1x_set* set, const adrc_design* design, double sample_period_s,
                                                 const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                 adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_design_gains(adrc_q15pidf1x_set* set, const adrc_pidf_gains* gains, double sample_period_s,
                                                       const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                       adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_init(adrc_q15pidf1x* ctrl, const adrc_design* design, double sample_period_s,
                                               const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                               adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_init_gains(adrc_q15pidf1x* ctrl, const adrc_pidf_gains* gains, double sample_period_s,
                                                     const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                     adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_init_from_set(adrc_q15pidf1x* ctrl, const adrc_q15pidf1x_set* set);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_apply(adrc_q15pidf1x* ctrl, const adrc_q15pidf1x_set* set);
int16_t adrc_q15pidf1x_step(adrc_q15pidf1x* ctrl, int16_t r, int16_t y);
int16_t adrc_q15pidf1x_step_ff(adrc_q15pidf1x* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15pidf1x_set_manual(adrc_q15pidf1x* ctrl, int16_t u_manual);
void adrc_q15pidf1x_set_automatic(adrc_q15pidf1x* ctrl);
bool adrc_q15pidf1x_is_manual(const adrc_q15pidf1x* ctrl);
void adrc_q15pidf1x_set_applied_command(adrc_q15pidf1x* ctrl, int16_t u_applied);
int16_t adrc_q15pidf1x_applied_command(const adrc_q15pidf1x* ctrl);
bool adrc_q15pidf1x_saturated(const adrc_q15pidf1x* ctrl);
void adrc_q15pidf1x_clear_saturation(adrc_q15pidf1x* ctrl);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_set_limits(adrc_q15pidf1x* ctrl, const adrc_q15_limits* limits);

ADRC_NODISCARD adrc_status adrc_q15pidf2x_design(adrc_q15pidf2x_set* set, const adrc_design* design, double sample_period_s,
                                                 const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                 adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_design_gains(adrc_q15pidf2x_set* set, const adrc_pidf_gains* gains, double sample_period_s,
                                                       const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                       adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_init(adrc_q15pidf2x* ctrl, const adrc_design* design, double sample_period_s,
                                               const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                               adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_init_gains(adrc_q15pidf2x* ctrl, const adrc_pidf_gains* gains, double sample_period_s,
                                                     const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                                     adrc_anti_windup anti_windup);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_init_from_set(adrc_q15pidf2x* ctrl, const adrc_q15pidf2x_set* set);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_apply(adrc_q15pidf2x* ctrl, const adrc_q15pidf2x_set* set);
int16_t adrc_q15pidf2x_step(adrc_q15pidf2x* ctrl, int16_t r, int16_t y);
int16_t adrc_q15pidf2x_step_ff(adrc_q15pidf2x* ctrl, int16_t r, int16_t y, int16_t u_ff);
void adrc_q15pidf2x_set_manual(adrc_q15pidf2x* ctrl, int16_t u_manual);
void adrc_q15pidf2x_set_automatic(adrc_q15pidf2x* ctrl);
bool adrc_q15pidf2x_is_manual(const adrc_q15pidf2x* ctrl);
void adrc_q15pidf2x_set_applied_command(adrc_q15pidf2x* ctrl, int16_t u_applied);
int16_t adrc_q15pidf2x_applied_command(const adrc_q15pidf2x* ctrl);
bool adrc_q15pidf2x_saturated(const adrc_q15pidf2x* ctrl);
void adrc_q15pidf2x_clear_saturation(adrc_q15pidf2x* ctrl);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_set_limits(adrc_q15pidf2x* ctrl, const adrc_q15_limits* limits);

/* ---- Reports, presets and Q15 limits without double ---------------------
 * For every controller type X:
 *
 *   X_limited(ctrl)       true when the last tick's command was clamped by the
 *                         magnitude or the rate limit (the law's command, u_ff
 *                         included, is not the applied one); false in manual
 *                         mode and after an init; a refused input (float: NaN,
 *                         infinity) leaves it as it was. Not sticky.
 *
 * For the PIDF types (adrc_pidf1f, adrc_pidf2f, adrc_q15pidf1 ... _q15pidf2x):
 *
 *   X_preset(ctrl, u)     bumpless preset: the next automatic tick's command is u
 *                         (magnitude-limited, u_ff included) whatever its r and y,
 *                         as on the return from manual mode; O(1), no double.
 *                         Float: a NaN or infinite u raises the fault flag and
 *                         changes nothing else.
 *
 * For the Q15 PIDF types (adrc_q15pidf1 ... adrc_q15pidf2x), the design
 * functions with the anti-windup tracking time Tt (seconds, >= h; 0: the
 * default, the ADRC's own from a design, sqrt(Ti Td) or Ti from raw gains;
 * refused with ADRC_STATUS_INVALID_TRACKING_TIME if NaN, < 0 or in (0, h)):
 *
 *   X_design_tracking(set, design, h, scaling, limits, anti_windup, tracking_time_s)
 *   X_design_gains_tracking(set, gains, h, scaling, limits, anti_windup, tracking_time_s)
 *
 * For the Q15 types:
 *
 *   X_set_limits_q15(ctrl, u_min, u_max, max_step)
 *                         new limits from raw Q15 values, the state kept: u_min,
 *                         u_max raw Q15 of the command's full scale U (the bounds
 *                         as they are, nothing rounded), max_step the largest
 *                         change of the command per tick in Q15 LSB (0: no rate
 *                         limit; a rate R units/s at period h is floor(R h / U
 *                         32768)). Refused with ADRC_STATUS_INVALID_LIMITS unless
 *                         u_min < u_max, and then nothing changes. O(1), integer
 *                         arithmetic only: safe for a limit that changes every tick.
 */
bool adrc_adrc1f_limited(const adrc_adrc1f* ctrl);
bool adrc_adrc2f_limited(const adrc_adrc2f* ctrl);
bool adrc_pidf1f_limited(const adrc_pidf1f* ctrl);
bool adrc_pidf2f_limited(const adrc_pidf2f* ctrl);
bool adrc_q15adrc1_limited(const adrc_q15adrc1* ctrl);
bool adrc_q15adrc2_limited(const adrc_q15adrc2* ctrl);
bool adrc_q15pidf1_limited(const adrc_q15pidf1* ctrl);
bool adrc_q15pidf2_limited(const adrc_q15pidf2* ctrl);
bool adrc_q15adrc1x_limited(const adrc_q15adrc1x* ctrl);
bool adrc_q15adrc2x_limited(const adrc_q15adrc2x* ctrl);
bool adrc_q15pidf1x_limited(const adrc_q15pidf1x* ctrl);
bool adrc_q15pidf2x_limited(const adrc_q15pidf2x* ctrl);
void adrc_pidf1f_preset(adrc_pidf1f* ctrl, float u);
void adrc_pidf2f_preset(adrc_pidf2f* ctrl, float u);
void adrc_q15pidf1_preset(adrc_q15pidf1* ctrl, int16_t u);
void adrc_q15pidf2_preset(adrc_q15pidf2* ctrl, int16_t u);
void adrc_q15pidf1x_preset(adrc_q15pidf1x* ctrl, int16_t u);
void adrc_q15pidf2x_preset(adrc_q15pidf2x* ctrl, int16_t u);
ADRC_NODISCARD adrc_status adrc_q15pidf1_design_tracking(adrc_q15pidf1_set* set, const adrc_design* design, double sample_period_s,
                                             const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                             adrc_anti_windup anti_windup, double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf1_design_gains_tracking(adrc_q15pidf1_set* set, const adrc_pidf_gains* gains,
                                                   double sample_period_s, const adrc_q15_scaling* scaling,
                                                   const adrc_limits_d* limits, adrc_anti_windup anti_windup,
                                                   double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf2_design_tracking(adrc_q15pidf2_set* set, const adrc_design* design, double sample_period_s,
                                             const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                             adrc_anti_windup anti_windup, double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf2_design_gains_tracking(adrc_q15pidf2_set* set, const adrc_pidf_gains* gains,
                                                   double sample_period_s, const adrc_q15_scaling* scaling,
                                                   const adrc_limits_d* limits, adrc_anti_windup anti_windup,
                                                   double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_design_tracking(adrc_q15pidf1x_set* set, const adrc_design* design, double sample_period_s,
                                             const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                             adrc_anti_windup anti_windup, double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_design_gains_tracking(adrc_q15pidf1x_set* set, const adrc_pidf_gains* gains,
                                                   double sample_period_s, const adrc_q15_scaling* scaling,
                                                   const adrc_limits_d* limits, adrc_anti_windup anti_windup,
                                                   double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_design_tracking(adrc_q15pidf2x_set* set, const adrc_design* design, double sample_period_s,
                                             const adrc_q15_scaling* scaling, const adrc_limits_d* limits,
                                             adrc_anti_windup anti_windup, double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_design_gains_tracking(adrc_q15pidf2x_set* set, const adrc_pidf_gains* gains,
                                                   double sample_period_s, const adrc_q15_scaling* scaling,
                                                   const adrc_limits_d* limits, adrc_anti_windup anti_windup,
                                                   double tracking_time_s);
ADRC_NODISCARD adrc_status adrc_q15adrc1_set_limits_q15(adrc_q15adrc1* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15adrc2_set_limits_q15(adrc_q15adrc2* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15pidf1_set_limits_q15(adrc_q15pidf1* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15pidf2_set_limits_q15(adrc_q15pidf2* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15adrc1x_set_limits_q15(adrc_q15adrc1x* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15adrc2x_set_limits_q15(adrc_q15adrc2x* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15pidf1x_set_limits_q15(adrc_q15pidf1x* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);
ADRC_NODISCARD adrc_status adrc_q15pidf2x_set_limits_q15(adrc_q15pidf2x* ctrl, int16_t u_min, int16_t u_max, uint16_t max_step);

/* ---- Plausible measurements (every type) ---------------------------------
 * X_set_measurement_range(ctrl, y_min, y_max): a sample y outside [y_min,
 * y_max] raises the fault flag, returns the last command (limited) and
 * leaves the state untouched; the next sample inside continues. Float in
 * units of y (a NaN bound or y_min >= y_max: ADRC_STATUS_INVALID_LIMITS);
 * Q15 in raw Q15 of the y full scale (y_min > y_max: INVALID_LIMITS). Off
 * by default (float: +-infinity; Q15: -32768 ... 32767). Not concurrently
 * with step (adrc/mailbox.h has no part for it: set it before the tick).
 * X_fault / X_clear_fault for the Q15 types: the flag of a sample outside
 * the range (the float types have them above). */
ADRC_NODISCARD adrc_status adrc_adrc1f_set_measurement_range(adrc_adrc1f* ctrl, float y_min, float y_max);
ADRC_NODISCARD adrc_status adrc_adrc2f_set_measurement_range(adrc_adrc2f* ctrl, float y_min, float y_max);
ADRC_NODISCARD adrc_status adrc_pidf1f_set_measurement_range(adrc_pidf1f* ctrl, float y_min, float y_max);
ADRC_NODISCARD adrc_status adrc_pidf2f_set_measurement_range(adrc_pidf2f* ctrl, float y_min, float y_max);
/* NOLINTBEGIN(cppcoreguidelines-macro-usage, bugprone-macro-parentheses): C declarations per type */
#define ADRC_Q15_RANGE_FUNCTIONS_(X)                                                 \
  ADRC_NODISCARD adrc_status X##_set_measurement_range(X* ctrl, int16_t y_min, int16_t y_max); \
  bool X##_fault(const X* ctrl);                                                     \
  void X##_clear_fault(X* ctrl)
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15adrc1);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15adrc2);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15pidf1);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15pidf2);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15adrc1x);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15adrc2x);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15pidf1x);
ADRC_Q15_RANGE_FUNCTIONS_(adrc_q15pidf2x);
/* NOLINTEND(cppcoreguidelines-macro-usage, bugprone-macro-parentheses) */

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* ADRC_ADRC_H */
