/* c_sets_check.c: written by tests/tools/c_sets_test.py (6 designs, seed 3); do not edit.
 * adrc_c_sets_check() compares the sets of design_<i>.h, made at build time by
 * `adrc tune --emit c`, with the sets the C API designs at run time. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "adrc/adrc.h"
#include "design_0.h"
#include "design_1.h"
#include "design_2.h"
#include "design_3.h"
#include "design_4.h"
#include "design_5.h"

unsigned adrc_c_sets_check(unsigned* sets_checked, unsigned* first_failed_line);
static unsigned failures, first_failure;
#define CHECK(c) do { if (!(c)) { if (failures++ == 0) first_failure = __LINE__; } } while (0)
static uint32_t lcg = 12345u;
static double next_unit(void) { lcg = lcg * 1664525u + 1013904223u; return (double)(lcg >> 8) / 8388608.0 - 1.0; }
/* The design's own model plant y^(n) = b0 u, explicit Euler per tick. */
typedef struct { double y, v; } plant;
static plant pa, pb;
static void plant_reset(plant* p) { p->y = 0.0; p->v = 0.0; }
static void plant_tick(plant* p, int order, double h, double b0, double u) {
  if (order == 1) { p->y += h * b0 * u; } else { p->y += h * p->v; p->v += h * b0 * u; }
}
static int16_t to_q15(double x) { return (int16_t)(x > 32767.0 ? 32767.0 : x < -32767.0 ? -32767.0 : x); }

/* One float set: `built` by the generated function, `made` by design_call (which
 * fills `made`); controllers a and b of type X, each in a closed loop with the
 * model plant (order, h, b0) for 400 ticks from a step of r_step, with noise and
 * the feed-forward input on every fourth tick: bit-identical commands. */
#define FLOAT_SET_CHECK(X, generated, design_call, order, h, b0, r_step)                         \
  do {                                                                                         \
    X##_set built, made;                                                                       \
    X a, b;                                                                                    \
    CHECK(generated(NULL) == ADRC_STATUS_NULL_POINTER);                                        \
    CHECK(generated(&built) == ADRC_STATUS_OK);                                                \
    CHECK(design_call == ADRC_STATUS_OK);                                                      \
    CHECK(X##_init_from_set(&a, &built) == ADRC_STATUS_OK);                                    \
    CHECK(X##_init_from_set(&b, &made) == ADRC_STATUS_OK);                                     \
    plant_reset(&pa);                                                                          \
    plant_reset(&pb);                                                                          \
    for (k = 0; k < 400; ++k) {                                                                \
      float r = (float)(r_step), noise = (float)((r_step) * 1e-3 * next_unit()), ua, ub;       \
      float ya = (float)pa.y + noise, yb = (float)pb.y + noise;                                \
      if (k % 4 == 3) {                                                                        \
        float ff = (float)next_unit();                                                         \
        ua = X##_step_ff(&a, r, ya, ff);                                                       \
        ub = X##_step_ff(&b, r, yb, ff);                                                       \
      } else {                                                                                 \
        ua = X##_step(&a, r, ya);                                                              \
        ub = X##_step(&b, r, yb);                                                              \
      }                                                                                        \
      CHECK(memcmp(&ua, &ub, sizeof ua) == 0);                                                 \
      plant_tick(&pa, order, h, b0, ua);                                                       \
      plant_tick(&pb, order, h, b0, ub);                                                       \
    }                                                                                          \
    ++checked;                                                                                 \
  } while (0)

/* One Q15 set, the same way: the standard-precision type X gives the same
 * init_from_set status from both sets, and the extended type X##x steps them;
 * r_q and noise_lsb in Q15 LSB, y_lsb and u_lsb the full scales / 32768. */
#define Q15_SET_CHECK(X, generated, design_call, order, h, b0, r_q, noise_lsb, y_lsb, u_lsb)     \
  do {                                                                                         \
    X##_set built, made;                                                                       \
    X sa, sb;                                                                                  \
    X##x a, b;                                                                                 \
    CHECK(generated(NULL) == ADRC_STATUS_NULL_POINTER);                                        \
    CHECK(generated(&built) == ADRC_STATUS_OK);                                                \
    CHECK(design_call == ADRC_STATUS_OK);                                                      \
    CHECK(X##_init_from_set(&sa, &built) == X##_init_from_set(&sb, &made));                    \
    CHECK(X##x_init_from_set(&a, &built) == ADRC_STATUS_OK);                                   \
    CHECK(X##x_init_from_set(&b, &made) == ADRC_STATUS_OK);                                    \
    plant_reset(&pa);                                                                          \
    plant_reset(&pb);                                                                          \
    for (k = 0; k < 400; ++k) {                                                                \
      double noise = (noise_lsb) * next_unit();                                                \
      int16_t r = (r_q), ya = to_q15(pa.y / (y_lsb) + noise), yb = to_q15(pb.y / (y_lsb) + noise), ua, ub; \
      if (k % 4 == 3) {                                                                        \
        int16_t ff = (int16_t)(next_unit() * 1024.0);                                          \
        ua = X##x_step_ff(&a, r, ya, ff);                                                      \
        ub = X##x_step_ff(&b, r, yb, ff);                                                      \
      } else {                                                                                 \
        ua = X##x_step(&a, r, ya);                                                             \
        ub = X##x_step(&b, r, yb);                                                             \
      }                                                                                        \
      CHECK(ua == ub);                                                                         \
      plant_tick(&pa, order, h, b0, ua * (u_lsb));                                             \
      plant_tick(&pb, order, h, b0, ub * (u_lsb));                                             \
    }                                                                                          \
    ++checked;                                                                                 \
  } while (0)

unsigned adrc_c_sets_check(unsigned* sets_checked, unsigned* first_failed_line) {
  int k;
  unsigned checked = 0;
  failures = 0;
  first_failure = 0;
  { /* design_0 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.012839; design.observer_factor = 18.487; design.b0 = -106.659;
    limits_f.u_min = -0.599877f; limits_f.u_max = 0.599877f;
    options.limits = limits_f;
    FLOAT_SET_CHECK(adrc_adrc1f, design_0_adrc1f_set, adrc_adrc1f_design(&made, &design, 0.000234727, &limits_f), 1, 0.000234727, -106.659, 0.010268356312839715);
    FLOAT_SET_CHECK(adrc_pidf1f, design_0_pidf1f_set, adrc_pidf1f_design(&made, &design, 0.000234727, &options), 1, 0.000234727, -106.659, 0.010268356312839715);
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 97.0364; scaling.u_full_scale = 0.599877;
      limits_d.u_min = -0.599877; limits_d.u_max = 0.599877;
      Q15_SET_CHECK(adrc_q15adrc1, design_0_q15adrc1_set, adrc_q15adrc1_design(&made, &design, 0.000234727, &scaling, &limits_d), 1, 0.000234727, -106.659, 64, 1.0, 0.00296131591796875, 1.8306793212890625e-05);
      Q15_SET_CHECK(adrc_q15pidf1, design_0_q15pidf1_set, adrc_q15pidf1_design(&made, &design, 0.000234727, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING), 1, 0.000234727, -106.659, 64, 1.0, 0.00296131591796875, 1.8306793212890625e-05);
    }
  }
  { /* design_1 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 2; design.settling_time_s = 0.0549894; design.observer_factor = 5.0; design.b0 = -149.384;
    limits_f.u_min = -0.147846f; limits_f.u_max = 0.147846f;
    options.limits = limits_f;
    FLOAT_SET_CHECK(adrc_adrc2f, design_1_adrc2f_set, adrc_adrc2f_design(&made, &design, 0.000145846, &limits_f), 2, 0.000145846, -149.384, 9.275538426533346e-05);
    FLOAT_SET_CHECK(adrc_pidf2f, design_1_pidf2f_set, adrc_pidf2f_design(&made, &design, 0.000145846, &options), 2, 0.000145846, -149.384, 9.275538426533346e-05);
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 21.4637; scaling.u_full_scale = 1.47846;
      limits_d.u_min = -0.147846; limits_d.u_max = 0.147846;
      Q15_SET_CHECK(adrc_q15adrc2, design_1_q15adrc2_set, adrc_q15adrc2_design(&made, &design, 0.000145846, &scaling, &limits_d), 2, 0.000145846, -149.384, 64, 1.0, 0.0006550201416015625, 4.51190185546875e-05);
      Q15_SET_CHECK(adrc_q15pidf2, design_1_q15pidf2_set, adrc_q15pidf2_design(&made, &design, 0.000145846, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING), 2, 0.000145846, -149.384, 64, 1.0, 0.0006550201416015625, 4.51190185546875e-05);
    }
  }
  { /* design_2 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.492313; design.observer_factor = 3.0; design.b0 = 23.1071;
    limits_f.u_min = -5.76063f; limits_f.u_max = 5.76063f;
    options.limits = limits_f;
    FLOAT_SET_CHECK(adrc_adrc1f, design_2_adrc1f_set, adrc_adrc1f_design(&made, &design, 0.00107875, &limits_f), 1, 0.00107875, 23.1071, 0.8191562374206631);
    FLOAT_SET_CHECK(adrc_pidf1f, design_2_pidf1f_set, adrc_pidf1f_design(&made, &design, 0.00107875, &options), 1, 0.00107875, 23.1071, 0.8191562374206631);
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 23.138; scaling.u_full_scale = 57.6063;
      limits_d.u_min = -5.76063; limits_d.u_max = 5.76063;
      Q15_SET_CHECK(adrc_q15adrc1, design_2_q15adrc1_set, adrc_q15adrc1_design(&made, &design, 0.00107875, &scaling, &limits_d), 1, 0.00107875, 23.1071, 1160, 1.16, 0.00070611572265625, 0.0017580047607421874);
      Q15_SET_CHECK(adrc_q15pidf1, design_2_q15pidf1_set, adrc_q15pidf1_design(&made, &design, 0.00107875, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING), 1, 0.00107875, 23.1071, 1160, 1.16, 0.00070611572265625, 0.0017580047607421874);
    }
  }
  { /* design_3 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 2; design.settling_time_s = 0.0674015; design.observer_factor = 12.332; design.b0 = -3319.01;
    limits_f.u_min = -5.58718f; limits_f.u_max = 5.58718f;
    options.limits = limits_f;
    FLOAT_SET_CHECK(adrc_adrc2f, design_3_adrc2f_set, adrc_adrc2f_design(&made, &design, 4.8372e-05, &limits_f), 2, 4.8372e-05, -3319.01, 0.11700592411904638);
    FLOAT_SET_CHECK(adrc_pidf2f, design_3_pidf2f_set, adrc_pidf2f_design(&made, &design, 4.8372e-05, &options), 2, 4.8372e-05, -3319.01, 0.11700592411904638);
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 0.690331; scaling.u_full_scale = 55.8718;
      limits_d.u_min = -5.58718; limits_d.u_max = 5.58718;
      Q15_SET_CHECK(adrc_q15adrc2, design_3_q15adrc2_set, adrc_q15adrc2_design(&made, &design, 4.8372e-05, &scaling, &limits_d), 2, 4.8372e-05, -3319.01, 5554, 5.554, 2.1067230224609376e-05, 0.001705072021484375);
      Q15_SET_CHECK(adrc_q15pidf2, design_3_q15pidf2_set, adrc_q15pidf2_design(&made, &design, 4.8372e-05, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING), 2, 4.8372e-05, -3319.01, 5554, 5.554, 2.1067230224609376e-05, 0.001705072021484375);
    }
  }
  { /* design_4 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.0840166; design.observer_factor = 3.0; design.b0 = -146.177;
    limits_f.u_min = -0.0632783f; limits_f.u_max = 0.0632783f;
    options.limits = limits_f;
    FLOAT_SET_CHECK(adrc_adrc1f, design_4_adrc1f_set, adrc_adrc1f_design(&made, &design, 0.000622965, &limits_f), 1, 0.000622965, -146.177, 0.009714243002207263);
    FLOAT_SET_CHECK(adrc_pidf1f, design_4_pidf1f_set, adrc_pidf1f_design(&made, &design, 0.000622965, &options), 1, 0.000622965, -146.177, 0.009714243002207263);
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 2.79257; scaling.u_full_scale = 0.632783;
      limits_d.u_min = -0.0632783; limits_d.u_max = 0.0632783;
      Q15_SET_CHECK(adrc_q15adrc1, design_4_q15adrc1_set, adrc_q15adrc1_design(&made, &design, 0.000622965, &scaling, &limits_d), 1, 0.000622965, -146.177, 114, 1.0, 8.522247314453125e-05, 1.9311004638671875e-05);
      Q15_SET_CHECK(adrc_q15pidf1, design_4_q15pidf1_set, adrc_q15pidf1_design(&made, &design, 0.000622965, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING), 1, 0.000622965, -146.177, 114, 1.0, 8.522247314453125e-05, 1.9311004638671875e-05);
    }
  }
  { /* design_5 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.0144907; design.observer_factor = 10.0; design.b0 = -9829.8;
    limits_f.u_min = -0.105123f; limits_f.u_max = 0.105123f;
    options.limits = limits_f;
    FLOAT_SET_CHECK(adrc_adrc1f, design_5_adrc1f_set, adrc_adrc1f_design(&made, &design, 3.24503e-05, &limits_f), 1, 3.24503e-05, -9829.8, 0.18717239880364722);
    FLOAT_SET_CHECK(adrc_pidf1f, design_5_pidf1f_set, adrc_pidf1f_design(&made, &design, 3.24503e-05, &options), 1, 3.24503e-05, -9829.8, 0.18717239880364722);
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 4.04329; scaling.u_full_scale = 0.105123;
      limits_d.u_min = -0.105123; limits_d.u_max = 0.105123;
      Q15_SET_CHECK(adrc_q15adrc1, design_5_q15adrc1_set, adrc_q15adrc1_design(&made, &design, 3.24503e-05, &scaling, &limits_d), 1, 3.24503e-05, -9829.8, 1517, 1.5170000000000001, 0.00012339141845703124, 3.208099365234375e-06);
      Q15_SET_CHECK(adrc_q15pidf1, design_5_q15pidf1_set, adrc_q15pidf1_design(&made, &design, 3.24503e-05, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING), 1, 3.24503e-05, -9829.8, 1517, 1.5170000000000001, 0.00012339141845703124, 3.208099365234375e-06);
    }
  }
  *sets_checked = checked;
  *first_failed_line = first_failure;
  return failures;
}
