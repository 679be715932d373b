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
    {
      adrc_adrc1f_set built, made;
      adrc_adrc1f a, b;
      CHECK(design_0_adrc1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_0_adrc1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_design(&made, &design, 0.000234727, &limits_f) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.010268356312839715, noise = (float)(0.010268356312839715 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_adrc1f_step_ff(&a, r, ya, ff); ub = adrc_adrc1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_adrc1f_step(&a, r, ya); ub = adrc_adrc1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 0.000234727, -106.659, ua); plant_tick(&pb, 1, 0.000234727, -106.659, ub);
      }
      ++checked;
    }
    {
      adrc_pidf1f_set built, made;
      adrc_pidf1f a, b;
      CHECK(design_0_pidf1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_0_pidf1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_design(&made, &design, 0.000234727, &options) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.010268356312839715, noise = (float)(0.010268356312839715 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_pidf1f_step_ff(&a, r, ya, ff); ub = adrc_pidf1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_pidf1f_step(&a, r, ya); ub = adrc_pidf1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 0.000234727, -106.659, ua); plant_tick(&pb, 1, 0.000234727, -106.659, ub);
      }
      ++checked;
    }
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 97.0364; scaling.u_full_scale = 0.599877;
      limits_d.u_min = -0.599877; limits_d.u_max = 0.599877;
      {
        adrc_q15adrc1_set built, made;
        adrc_q15adrc1 sa, sb;
        adrc_q15adrc1x a, b;
        CHECK(design_0_q15adrc1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_0_q15adrc1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_design(&made, &design, 0.000234727, &scaling, &limits_d) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_init_from_set(&sa, &built) == adrc_q15adrc1_init_from_set(&sb, &made));
        CHECK(adrc_q15adrc1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.0 * next_unit();
          int16_t r = 64, ya = to_q15(pa.y / 0.00296131591796875 + noise), yb = to_q15(pb.y / 0.00296131591796875 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15adrc1x_step_ff(&a, r, ya, ff); ub = adrc_q15adrc1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15adrc1x_step(&a, r, ya); ub = adrc_q15adrc1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 0.000234727, -106.659, ua * 1.8306793212890625e-05); plant_tick(&pb, 1, 0.000234727, -106.659, ub * 1.8306793212890625e-05);
        }
        ++checked;
      }
      {
        adrc_q15pidf1_set built, made;
        adrc_q15pidf1 sa, sb;
        adrc_q15pidf1x a, b;
        CHECK(design_0_q15pidf1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_0_q15pidf1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_design(&made, &design, 0.000234727, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_init_from_set(&sa, &built) == adrc_q15pidf1_init_from_set(&sb, &made));
        CHECK(adrc_q15pidf1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.0 * next_unit();
          int16_t r = 64, ya = to_q15(pa.y / 0.00296131591796875 + noise), yb = to_q15(pb.y / 0.00296131591796875 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15pidf1x_step_ff(&a, r, ya, ff); ub = adrc_q15pidf1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15pidf1x_step(&a, r, ya); ub = adrc_q15pidf1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 0.000234727, -106.659, ua * 1.8306793212890625e-05); plant_tick(&pb, 1, 0.000234727, -106.659, ub * 1.8306793212890625e-05);
        }
        ++checked;
      }
    }
  }
  { /* design_1 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 2; design.settling_time_s = 0.0549894; design.observer_factor = 5.0; design.b0 = -149.384;
    limits_f.u_min = -0.147846f; limits_f.u_max = 0.147846f;
    options.limits = limits_f;
    {
      adrc_adrc2f_set built, made;
      adrc_adrc2f a, b;
      CHECK(design_1_adrc2f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_1_adrc2f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc2f_design(&made, &design, 0.000145846, &limits_f) == ADRC_STATUS_OK);
      CHECK(adrc_adrc2f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc2f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)9.275538426533346e-05, noise = (float)(9.275538426533346e-05 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_adrc2f_step_ff(&a, r, ya, ff); ub = adrc_adrc2f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_adrc2f_step(&a, r, ya); ub = adrc_adrc2f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 2, 0.000145846, -149.384, ua); plant_tick(&pb, 2, 0.000145846, -149.384, ub);
      }
      ++checked;
    }
    {
      adrc_pidf2f_set built, made;
      adrc_pidf2f a, b;
      CHECK(design_1_pidf2f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_1_pidf2f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf2f_design(&made, &design, 0.000145846, &options) == ADRC_STATUS_OK);
      CHECK(adrc_pidf2f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf2f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)9.275538426533346e-05, noise = (float)(9.275538426533346e-05 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_pidf2f_step_ff(&a, r, ya, ff); ub = adrc_pidf2f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_pidf2f_step(&a, r, ya); ub = adrc_pidf2f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 2, 0.000145846, -149.384, ua); plant_tick(&pb, 2, 0.000145846, -149.384, ub);
      }
      ++checked;
    }
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 21.4637; scaling.u_full_scale = 1.47846;
      limits_d.u_min = -0.147846; limits_d.u_max = 0.147846;
      {
        adrc_q15adrc2_set built, made;
        adrc_q15adrc2 sa, sb;
        adrc_q15adrc2x a, b;
        CHECK(design_1_q15adrc2_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_1_q15adrc2_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc2_design(&made, &design, 0.000145846, &scaling, &limits_d) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc2_init_from_set(&sa, &built) == adrc_q15adrc2_init_from_set(&sb, &made));
        CHECK(adrc_q15adrc2x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc2x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.0 * next_unit();
          int16_t r = 64, ya = to_q15(pa.y / 0.0006550201416015625 + noise), yb = to_q15(pb.y / 0.0006550201416015625 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15adrc2x_step_ff(&a, r, ya, ff); ub = adrc_q15adrc2x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15adrc2x_step(&a, r, ya); ub = adrc_q15adrc2x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 2, 0.000145846, -149.384, ua * 4.51190185546875e-05); plant_tick(&pb, 2, 0.000145846, -149.384, ub * 4.51190185546875e-05);
        }
        ++checked;
      }
      {
        adrc_q15pidf2_set built, made;
        adrc_q15pidf2 sa, sb;
        adrc_q15pidf2x a, b;
        CHECK(design_1_q15pidf2_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_1_q15pidf2_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf2_design(&made, &design, 0.000145846, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf2_init_from_set(&sa, &built) == adrc_q15pidf2_init_from_set(&sb, &made));
        CHECK(adrc_q15pidf2x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf2x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.0 * next_unit();
          int16_t r = 64, ya = to_q15(pa.y / 0.0006550201416015625 + noise), yb = to_q15(pb.y / 0.0006550201416015625 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15pidf2x_step_ff(&a, r, ya, ff); ub = adrc_q15pidf2x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15pidf2x_step(&a, r, ya); ub = adrc_q15pidf2x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 2, 0.000145846, -149.384, ua * 4.51190185546875e-05); plant_tick(&pb, 2, 0.000145846, -149.384, ub * 4.51190185546875e-05);
        }
        ++checked;
      }
    }
  }
  { /* design_2 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.492313; design.observer_factor = 3.0; design.b0 = 23.1071;
    limits_f.u_min = -5.76063f; limits_f.u_max = 5.76063f;
    options.limits = limits_f;
    {
      adrc_adrc1f_set built, made;
      adrc_adrc1f a, b;
      CHECK(design_2_adrc1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_2_adrc1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_design(&made, &design, 0.00107875, &limits_f) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.8191562374206631, noise = (float)(0.8191562374206631 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_adrc1f_step_ff(&a, r, ya, ff); ub = adrc_adrc1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_adrc1f_step(&a, r, ya); ub = adrc_adrc1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 0.00107875, 23.1071, ua); plant_tick(&pb, 1, 0.00107875, 23.1071, ub);
      }
      ++checked;
    }
    {
      adrc_pidf1f_set built, made;
      adrc_pidf1f a, b;
      CHECK(design_2_pidf1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_2_pidf1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_design(&made, &design, 0.00107875, &options) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.8191562374206631, noise = (float)(0.8191562374206631 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_pidf1f_step_ff(&a, r, ya, ff); ub = adrc_pidf1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_pidf1f_step(&a, r, ya); ub = adrc_pidf1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 0.00107875, 23.1071, ua); plant_tick(&pb, 1, 0.00107875, 23.1071, ub);
      }
      ++checked;
    }
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 23.138; scaling.u_full_scale = 57.6063;
      limits_d.u_min = -5.76063; limits_d.u_max = 5.76063;
      {
        adrc_q15adrc1_set built, made;
        adrc_q15adrc1 sa, sb;
        adrc_q15adrc1x a, b;
        CHECK(design_2_q15adrc1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_2_q15adrc1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_design(&made, &design, 0.00107875, &scaling, &limits_d) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_init_from_set(&sa, &built) == adrc_q15adrc1_init_from_set(&sb, &made));
        CHECK(adrc_q15adrc1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.16 * next_unit();
          int16_t r = 1160, ya = to_q15(pa.y / 0.00070611572265625 + noise), yb = to_q15(pb.y / 0.00070611572265625 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15adrc1x_step_ff(&a, r, ya, ff); ub = adrc_q15adrc1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15adrc1x_step(&a, r, ya); ub = adrc_q15adrc1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 0.00107875, 23.1071, ua * 0.0017580047607421874); plant_tick(&pb, 1, 0.00107875, 23.1071, ub * 0.0017580047607421874);
        }
        ++checked;
      }
      {
        adrc_q15pidf1_set built, made;
        adrc_q15pidf1 sa, sb;
        adrc_q15pidf1x a, b;
        CHECK(design_2_q15pidf1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_2_q15pidf1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_design(&made, &design, 0.00107875, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_init_from_set(&sa, &built) == adrc_q15pidf1_init_from_set(&sb, &made));
        CHECK(adrc_q15pidf1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.16 * next_unit();
          int16_t r = 1160, ya = to_q15(pa.y / 0.00070611572265625 + noise), yb = to_q15(pb.y / 0.00070611572265625 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15pidf1x_step_ff(&a, r, ya, ff); ub = adrc_q15pidf1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15pidf1x_step(&a, r, ya); ub = adrc_q15pidf1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 0.00107875, 23.1071, ua * 0.0017580047607421874); plant_tick(&pb, 1, 0.00107875, 23.1071, ub * 0.0017580047607421874);
        }
        ++checked;
      }
    }
  }
  { /* design_3 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 2; design.settling_time_s = 0.0674015; design.observer_factor = 12.332; design.b0 = -3319.01;
    limits_f.u_min = -5.58718f; limits_f.u_max = 5.58718f;
    options.limits = limits_f;
    {
      adrc_adrc2f_set built, made;
      adrc_adrc2f a, b;
      CHECK(design_3_adrc2f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_3_adrc2f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc2f_design(&made, &design, 4.8372e-05, &limits_f) == ADRC_STATUS_OK);
      CHECK(adrc_adrc2f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc2f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.11700592411904638, noise = (float)(0.11700592411904638 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_adrc2f_step_ff(&a, r, ya, ff); ub = adrc_adrc2f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_adrc2f_step(&a, r, ya); ub = adrc_adrc2f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 2, 4.8372e-05, -3319.01, ua); plant_tick(&pb, 2, 4.8372e-05, -3319.01, ub);
      }
      ++checked;
    }
    {
      adrc_pidf2f_set built, made;
      adrc_pidf2f a, b;
      CHECK(design_3_pidf2f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_3_pidf2f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf2f_design(&made, &design, 4.8372e-05, &options) == ADRC_STATUS_OK);
      CHECK(adrc_pidf2f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf2f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.11700592411904638, noise = (float)(0.11700592411904638 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_pidf2f_step_ff(&a, r, ya, ff); ub = adrc_pidf2f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_pidf2f_step(&a, r, ya); ub = adrc_pidf2f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 2, 4.8372e-05, -3319.01, ua); plant_tick(&pb, 2, 4.8372e-05, -3319.01, ub);
      }
      ++checked;
    }
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 0.690331; scaling.u_full_scale = 55.8718;
      limits_d.u_min = -5.58718; limits_d.u_max = 5.58718;
      {
        adrc_q15adrc2_set built, made;
        adrc_q15adrc2 sa, sb;
        adrc_q15adrc2x a, b;
        CHECK(design_3_q15adrc2_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_3_q15adrc2_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc2_design(&made, &design, 4.8372e-05, &scaling, &limits_d) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc2_init_from_set(&sa, &built) == adrc_q15adrc2_init_from_set(&sb, &made));
        CHECK(adrc_q15adrc2x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc2x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 5.554 * next_unit();
          int16_t r = 5554, ya = to_q15(pa.y / 2.1067230224609376e-05 + noise), yb = to_q15(pb.y / 2.1067230224609376e-05 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15adrc2x_step_ff(&a, r, ya, ff); ub = adrc_q15adrc2x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15adrc2x_step(&a, r, ya); ub = adrc_q15adrc2x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 2, 4.8372e-05, -3319.01, ua * 0.001705072021484375); plant_tick(&pb, 2, 4.8372e-05, -3319.01, ub * 0.001705072021484375);
        }
        ++checked;
      }
      {
        adrc_q15pidf2_set built, made;
        adrc_q15pidf2 sa, sb;
        adrc_q15pidf2x a, b;
        CHECK(design_3_q15pidf2_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_3_q15pidf2_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf2_design(&made, &design, 4.8372e-05, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf2_init_from_set(&sa, &built) == adrc_q15pidf2_init_from_set(&sb, &made));
        CHECK(adrc_q15pidf2x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf2x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 5.554 * next_unit();
          int16_t r = 5554, ya = to_q15(pa.y / 2.1067230224609376e-05 + noise), yb = to_q15(pb.y / 2.1067230224609376e-05 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15pidf2x_step_ff(&a, r, ya, ff); ub = adrc_q15pidf2x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15pidf2x_step(&a, r, ya); ub = adrc_q15pidf2x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 2, 4.8372e-05, -3319.01, ua * 0.001705072021484375); plant_tick(&pb, 2, 4.8372e-05, -3319.01, ub * 0.001705072021484375);
        }
        ++checked;
      }
    }
  }
  { /* design_4 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.0840166; design.observer_factor = 3.0; design.b0 = -146.177;
    limits_f.u_min = -0.0632783f; limits_f.u_max = 0.0632783f;
    options.limits = limits_f;
    {
      adrc_adrc1f_set built, made;
      adrc_adrc1f a, b;
      CHECK(design_4_adrc1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_4_adrc1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_design(&made, &design, 0.000622965, &limits_f) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.009714243002207263, noise = (float)(0.009714243002207263 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_adrc1f_step_ff(&a, r, ya, ff); ub = adrc_adrc1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_adrc1f_step(&a, r, ya); ub = adrc_adrc1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 0.000622965, -146.177, ua); plant_tick(&pb, 1, 0.000622965, -146.177, ub);
      }
      ++checked;
    }
    {
      adrc_pidf1f_set built, made;
      adrc_pidf1f a, b;
      CHECK(design_4_pidf1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_4_pidf1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_design(&made, &design, 0.000622965, &options) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.009714243002207263, noise = (float)(0.009714243002207263 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_pidf1f_step_ff(&a, r, ya, ff); ub = adrc_pidf1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_pidf1f_step(&a, r, ya); ub = adrc_pidf1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 0.000622965, -146.177, ua); plant_tick(&pb, 1, 0.000622965, -146.177, ub);
      }
      ++checked;
    }
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 2.79257; scaling.u_full_scale = 0.632783;
      limits_d.u_min = -0.0632783; limits_d.u_max = 0.0632783;
      {
        adrc_q15adrc1_set built, made;
        adrc_q15adrc1 sa, sb;
        adrc_q15adrc1x a, b;
        CHECK(design_4_q15adrc1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_4_q15adrc1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_design(&made, &design, 0.000622965, &scaling, &limits_d) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_init_from_set(&sa, &built) == adrc_q15adrc1_init_from_set(&sb, &made));
        CHECK(adrc_q15adrc1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.0 * next_unit();
          int16_t r = 114, ya = to_q15(pa.y / 8.522247314453125e-05 + noise), yb = to_q15(pb.y / 8.522247314453125e-05 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15adrc1x_step_ff(&a, r, ya, ff); ub = adrc_q15adrc1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15adrc1x_step(&a, r, ya); ub = adrc_q15adrc1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 0.000622965, -146.177, ua * 1.9311004638671875e-05); plant_tick(&pb, 1, 0.000622965, -146.177, ub * 1.9311004638671875e-05);
        }
        ++checked;
      }
      {
        adrc_q15pidf1_set built, made;
        adrc_q15pidf1 sa, sb;
        adrc_q15pidf1x a, b;
        CHECK(design_4_q15pidf1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_4_q15pidf1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_design(&made, &design, 0.000622965, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_init_from_set(&sa, &built) == adrc_q15pidf1_init_from_set(&sb, &made));
        CHECK(adrc_q15pidf1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.0 * next_unit();
          int16_t r = 114, ya = to_q15(pa.y / 8.522247314453125e-05 + noise), yb = to_q15(pb.y / 8.522247314453125e-05 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15pidf1x_step_ff(&a, r, ya, ff); ub = adrc_q15pidf1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15pidf1x_step(&a, r, ya); ub = adrc_q15pidf1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 0.000622965, -146.177, ua * 1.9311004638671875e-05); plant_tick(&pb, 1, 0.000622965, -146.177, ub * 1.9311004638671875e-05);
        }
        ++checked;
      }
    }
  }
  { /* design_5 */
    adrc_design design;
    adrc_limits_f limits_f = adrc_limits_f_none();
    adrc_pidf_options_f options = adrc_pidf_options_default();
    design.order = 1; design.settling_time_s = 0.0144907; design.observer_factor = 10.0; design.b0 = -9829.8;
    limits_f.u_min = -0.105123f; limits_f.u_max = 0.105123f;
    options.limits = limits_f;
    {
      adrc_adrc1f_set built, made;
      adrc_adrc1f a, b;
      CHECK(design_5_adrc1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_5_adrc1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_design(&made, &design, 3.24503e-05, &limits_f) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.18717239880364722, noise = (float)(0.18717239880364722 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_adrc1f_step_ff(&a, r, ya, ff); ub = adrc_adrc1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_adrc1f_step(&a, r, ya); ub = adrc_adrc1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 3.24503e-05, -9829.8, ua); plant_tick(&pb, 1, 3.24503e-05, -9829.8, ub);
      }
      ++checked;
    }
    {
      adrc_pidf1f_set built, made;
      adrc_pidf1f a, b;
      CHECK(design_5_pidf1f_set(NULL) == ADRC_STATUS_NULL_POINTER);
      CHECK(design_5_pidf1f_set(&built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_design(&made, &design, 3.24503e-05, &options) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&a, &built) == ADRC_STATUS_OK);
      CHECK(adrc_pidf1f_init_from_set(&b, &made) == ADRC_STATUS_OK);
      plant_reset(&pa); plant_reset(&pb);
      for (k = 0; k < 400; ++k) {
        float r = (float)0.18717239880364722, noise = (float)(0.18717239880364722 * 1e-3 * next_unit()), ua, ub;
        float ya = (float)pa.y + noise, yb = (float)pb.y + noise;
        if (k % 4 == 3) { float ff = (float)next_unit(); ua = adrc_pidf1f_step_ff(&a, r, ya, ff); ub = adrc_pidf1f_step_ff(&b, r, yb, ff); }
        else { ua = adrc_pidf1f_step(&a, r, ya); ub = adrc_pidf1f_step(&b, r, yb); }
        CHECK(memcmp(&ua, &ub, sizeof ua) == 0);
        plant_tick(&pa, 1, 3.24503e-05, -9829.8, ua); plant_tick(&pb, 1, 3.24503e-05, -9829.8, ub);
      }
      ++checked;
    }
    {
      adrc_q15_scaling scaling;
      adrc_limits_d limits_d = adrc_limits_d_none();
      scaling.y_full_scale = 4.04329; scaling.u_full_scale = 0.105123;
      limits_d.u_min = -0.105123; limits_d.u_max = 0.105123;
      {
        adrc_q15adrc1_set built, made;
        adrc_q15adrc1 sa, sb;
        adrc_q15adrc1x a, b;
        CHECK(design_5_q15adrc1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_5_q15adrc1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_design(&made, &design, 3.24503e-05, &scaling, &limits_d) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1_init_from_set(&sa, &built) == adrc_q15adrc1_init_from_set(&sb, &made));
        CHECK(adrc_q15adrc1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15adrc1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.5170000000000001 * next_unit();
          int16_t r = 1517, ya = to_q15(pa.y / 0.00012339141845703124 + noise), yb = to_q15(pb.y / 0.00012339141845703124 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15adrc1x_step_ff(&a, r, ya, ff); ub = adrc_q15adrc1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15adrc1x_step(&a, r, ya); ub = adrc_q15adrc1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 3.24503e-05, -9829.8, ua * 3.208099365234375e-06); plant_tick(&pb, 1, 3.24503e-05, -9829.8, ub * 3.208099365234375e-06);
        }
        ++checked;
      }
      {
        adrc_q15pidf1_set built, made;
        adrc_q15pidf1 sa, sb;
        adrc_q15pidf1x a, b;
        CHECK(design_5_q15pidf1_set(NULL) == ADRC_STATUS_NULL_POINTER);
        CHECK(design_5_q15pidf1_set(&built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_design(&made, &design, 3.24503e-05, &scaling, &limits_d, ADRC_ANTI_WINDUP_TRACKING) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1_init_from_set(&sa, &built) == adrc_q15pidf1_init_from_set(&sb, &made));
        CHECK(adrc_q15pidf1x_init_from_set(&a, &built) == ADRC_STATUS_OK);
        CHECK(adrc_q15pidf1x_init_from_set(&b, &made) == ADRC_STATUS_OK);
        plant_reset(&pa); plant_reset(&pb);
        for (k = 0; k < 400; ++k) {
          double noise = 1.5170000000000001 * next_unit();
          int16_t r = 1517, ya = to_q15(pa.y / 0.00012339141845703124 + noise), yb = to_q15(pb.y / 0.00012339141845703124 + noise), ua, ub;
          if (k % 4 == 3) { int16_t ff = (int16_t)(next_unit() * 1024.0); ua = adrc_q15pidf1x_step_ff(&a, r, ya, ff); ub = adrc_q15pidf1x_step_ff(&b, r, yb, ff); }
          else { ua = adrc_q15pidf1x_step(&a, r, ya); ub = adrc_q15pidf1x_step(&b, r, yb); }
          CHECK(ua == ub);
          plant_tick(&pa, 1, 3.24503e-05, -9829.8, ua * 3.208099365234375e-06); plant_tick(&pb, 1, 3.24503e-05, -9829.8, ub * 3.208099365234375e-06);
        }
        ++checked;
      }
    }
  }
  *sets_checked = checked;
  *first_failed_line = first_failure;
  return failures;
}
