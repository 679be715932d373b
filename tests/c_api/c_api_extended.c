/* tests/c_api/c_api_extended.c: the C API's Q15 controllers of the extended
 * precision (adrc_q15adrc1x, adrc_q15adrc2x, adrc_q15pidf1x, adrc_q15pidf2x)
 * from C99, in closed loop, stepped in lockstep with the same controllers
 * through the C++ API (c_api_extended_reference.cpp) and compared bit for
 * bit, tick by tick: the command, applied_command() and the flags
 * (saturated, manual).
 *
 * Per kind: a set of design A (order 2: one that needs the extended
 * precision; order 1: a standard set, which the extended types take too),
 * X_set_extended() of it, the standard type's refusal of an extended set
 * (init_from_set: ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION, the controller
 * left unconfigured with its commands 0; apply: the same status and not a
 * byte changed), the x type's design equal to the standard type's; then
 * CX_TICKS ticks of a simulated plant (float) with limits, a rate limit
 * event (set_limits), manual mode and back, feed-forward (step_ff), apply()
 * of design B with its limits, an externally applied command
 * (set_applied_command), clear_saturation(); every output inside the limits
 * in force, and, with a rate limit, an automatic tick from a command inside
 * them moves by at most max_step LSB. Prints a line per case and per failure,
 * and a hash of every command and flag. Host only (gcc and clang, -std=c99
 * -Wall -Wextra -Wpedantic -Werror). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adrc/adrc.h"
#include "c_api_extended.h"

static const char* const kNames[CX_KINDS] = {"q15adrc1x", "q15adrc2x", "q15pidf1x", "q15pidf2x"};
static const adrc_q15_scaling kScaling = {CX_Y_FS, CX_U_FS};

/* One controller of any x kind, through the C API. */
typedef struct anyx {
  int kind;
  union {
    adrc_q15adrc1x adrc1x;
    adrc_q15adrc2x adrc2x;
    adrc_q15pidf1x pidf1x;
    adrc_q15pidf2x pidf2x;
  } c;
} anyx;
/* A set of any kind (the x types take the standard types' sets). */
typedef union anyx_set {
  adrc_q15adrc1x_set adrc1x;
  adrc_q15adrc2x_set adrc2x;
  adrc_q15pidf1x_set pidf1x;
  adrc_q15pidf2x_set pidf2x;
} anyx_set;

static int failures_total = 0;
static void fail(const char* kind, const char* what, long got, long want) {
  printf("FAIL %s: %s: %ld, expected %ld\n", kind, what, got, want);
  ++failures_total;
}
#define EXPECT_EQ(kind, what, got, want)                          \
  do {                                                            \
    const long got_ = (long)(got), want_ = (long)(want);          \
    if (got_ != want_) fail(kNames[kind], what, got_, want_);     \
  } while (0)

static adrc_design design(int kind, double tsettle) {
  adrc_design d;
  d.order = CX_ORDER(kind);
  d.settling_time_s = tsettle;
  d.observer_factor = CX_G;
  d.b0 = CX_B0;
  return d;
}
/* |u| <= umax (units of u), |du/dt| <= rate (0: no rate limit). */
static adrc_limits_d limits(double umax, double rate) {
  adrc_limits_d l = adrc_limits_d_none();
  l.u_min = -umax;
  l.u_max = umax;
  if (rate > 0.0) l.rate_per_s = rate;
  return l;
}

/* The x type's design function (h: the kind's sample period unless given). */
static adrc_status design_x(int kind, anyx_set* s, double tsettle, double h, const adrc_limits_d* l) {
  const adrc_design d = design(kind, tsettle);
  switch (kind) {
    case CX_ADRC1X: return adrc_q15adrc1x_design(&s->adrc1x, &d, h, &kScaling, l);
    case CX_ADRC2X: return adrc_q15adrc2x_design(&s->adrc2x, &d, h, &kScaling, l);
    case CX_PIDF1X: return adrc_q15pidf1x_design(&s->pidf1x, &d, h, &kScaling, l, ADRC_ANTI_WINDUP_TRACKING);
    default: return adrc_q15pidf2x_design(&s->pidf2x, &d, h, &kScaling, l, ADRC_ANTI_WINDUP_TRACKING);
  }
}
/* The standard type's design function: the same set. */
static adrc_status design_standard(int kind, anyx_set* s, double tsettle, double h, const adrc_limits_d* l) {
  const adrc_design d = design(kind, tsettle);
  switch (kind) {
    case CX_ADRC1X: return adrc_q15adrc1_design(&s->adrc1x, &d, h, &kScaling, l);
    case CX_ADRC2X: return adrc_q15adrc2_design(&s->adrc2x, &d, h, &kScaling, l);
    case CX_PIDF1X: return adrc_q15pidf1_design(&s->pidf1x, &d, h, &kScaling, l, ADRC_ANTI_WINDUP_TRACKING);
    default: return adrc_q15pidf2_design(&s->pidf2x, &d, h, &kScaling, l, ADRC_ANTI_WINDUP_TRACKING);
  }
}
static bool set_extended(int kind, const anyx_set* s) {
  switch (kind) {
    case CX_ADRC1X: return adrc_q15adrc1_set_extended(&s->adrc1x);
    case CX_ADRC2X: return adrc_q15adrc2_set_extended(&s->adrc2x);
    case CX_PIDF1X: return adrc_q15pidf1_set_extended(&s->pidf1x);
    default: return adrc_q15pidf2_set_extended(&s->pidf2x);
  }
}
static adrc_status init_from_set(anyx* a, const anyx_set* s) {
  switch (a->kind) {
    case CX_ADRC1X: return adrc_q15adrc1x_init_from_set(&a->c.adrc1x, &s->adrc1x);
    case CX_ADRC2X: return adrc_q15adrc2x_init_from_set(&a->c.adrc2x, &s->adrc2x);
    case CX_PIDF1X: return adrc_q15pidf1x_init_from_set(&a->c.pidf1x, &s->pidf1x);
    default: return adrc_q15pidf2x_init_from_set(&a->c.pidf2x, &s->pidf2x);
  }
}
/* X_init: design A in one call. */
static adrc_status init_direct(anyx* a) {
  const adrc_design d = design(a->kind, CX_TSETTLE_A(a->kind));
  const adrc_limits_d l = limits(CX_UMAX_A, 0.0);
  const double h = CX_H(a->kind);
  switch (a->kind) {
    case CX_ADRC1X: return adrc_q15adrc1x_init(&a->c.adrc1x, &d, h, &kScaling, &l);
    case CX_ADRC2X: return adrc_q15adrc2x_init(&a->c.adrc2x, &d, h, &kScaling, &l);
    case CX_PIDF1X: return adrc_q15pidf1x_init(&a->c.pidf1x, &d, h, &kScaling, &l, ADRC_ANTI_WINDUP_TRACKING);
    default: return adrc_q15pidf2x_init(&a->c.pidf2x, &d, h, &kScaling, &l, ADRC_ANTI_WINDUP_TRACKING);
  }
}
static adrc_status apply(anyx* a, const anyx_set* s) {
  switch (a->kind) {
    case CX_ADRC1X: return adrc_q15adrc1x_apply(&a->c.adrc1x, &s->adrc1x);
    case CX_ADRC2X: return adrc_q15adrc2x_apply(&a->c.adrc2x, &s->adrc2x);
    case CX_PIDF1X: return adrc_q15pidf1x_apply(&a->c.pidf1x, &s->pidf1x);
    default: return adrc_q15pidf2x_apply(&a->c.pidf2x, &s->pidf2x);
  }
}
static int16_t step(anyx* a, int16_t r, int16_t y, int ff, int16_t u_ff) {
  switch (a->kind) {
    case CX_ADRC1X:
      return ff ? adrc_q15adrc1x_step_ff(&a->c.adrc1x, r, y, u_ff) : adrc_q15adrc1x_step(&a->c.adrc1x, r, y);
    case CX_ADRC2X:
      return ff ? adrc_q15adrc2x_step_ff(&a->c.adrc2x, r, y, u_ff) : adrc_q15adrc2x_step(&a->c.adrc2x, r, y);
    case CX_PIDF1X:
      return ff ? adrc_q15pidf1x_step_ff(&a->c.pidf1x, r, y, u_ff) : adrc_q15pidf1x_step(&a->c.pidf1x, r, y);
    default: return ff ? adrc_q15pidf2x_step_ff(&a->c.pidf2x, r, y, u_ff) : adrc_q15pidf2x_step(&a->c.pidf2x, r, y);
  }
}
/* bit 0: saturated, bit 1: manual (as cx_ref_flags). */
static int flags(const anyx* a) {
  switch (a->kind) {
    case CX_ADRC1X:
      return (adrc_q15adrc1x_saturated(&a->c.adrc1x) ? 1 : 0) | (adrc_q15adrc1x_is_manual(&a->c.adrc1x) ? 2 : 0);
    case CX_ADRC2X:
      return (adrc_q15adrc2x_saturated(&a->c.adrc2x) ? 1 : 0) | (adrc_q15adrc2x_is_manual(&a->c.adrc2x) ? 2 : 0);
    case CX_PIDF1X:
      return (adrc_q15pidf1x_saturated(&a->c.pidf1x) ? 1 : 0) | (adrc_q15pidf1x_is_manual(&a->c.pidf1x) ? 2 : 0);
    default:
      return (adrc_q15pidf2x_saturated(&a->c.pidf2x) ? 1 : 0) | (adrc_q15pidf2x_is_manual(&a->c.pidf2x) ? 2 : 0);
  }
}
static int16_t applied(const anyx* a) {
  switch (a->kind) {
    case CX_ADRC1X: return adrc_q15adrc1x_applied_command(&a->c.adrc1x);
    case CX_ADRC2X: return adrc_q15adrc2x_applied_command(&a->c.adrc2x);
    case CX_PIDF1X: return adrc_q15pidf1x_applied_command(&a->c.pidf1x);
    default: return adrc_q15pidf2x_applied_command(&a->c.pidf2x);
  }
}
/* An event through the C API; returns its status (0 where the call has none). */
static int event(anyx* a, int ev, int16_t arg) {
  switch (ev) {
    case CX_EV_LIMITS: {
      const adrc_limits_d l = limits(CX_UMAX_L(a->kind), CX_RATE_L);
      adrc_q15_limits q;
      const adrc_status designed = adrc_q15_limits_design(&q, &l, &kScaling, CX_H(a->kind));
      if (designed != ADRC_STATUS_OK) return (int)designed; /* a refused design leaves q unfilled */
      switch (a->kind) {
        case CX_ADRC1X: return (int)adrc_q15adrc1x_set_limits(&a->c.adrc1x, &q);
        case CX_ADRC2X: return (int)adrc_q15adrc2x_set_limits(&a->c.adrc2x, &q);
        case CX_PIDF1X: return (int)adrc_q15pidf1x_set_limits(&a->c.pidf1x, &q);
        default: return (int)adrc_q15pidf2x_set_limits(&a->c.pidf2x, &q);
      }
    }
    case CX_EV_MANUAL:
      switch (a->kind) {
        case CX_ADRC1X: adrc_q15adrc1x_set_manual(&a->c.adrc1x, arg); break;
        case CX_ADRC2X: adrc_q15adrc2x_set_manual(&a->c.adrc2x, arg); break;
        case CX_PIDF1X: adrc_q15pidf1x_set_manual(&a->c.pidf1x, arg); break;
        default: adrc_q15pidf2x_set_manual(&a->c.pidf2x, arg); break;
      }
      return 0;
    case CX_EV_AUTOMATIC:
      switch (a->kind) {
        case CX_ADRC1X: adrc_q15adrc1x_set_automatic(&a->c.adrc1x); break;
        case CX_ADRC2X: adrc_q15adrc2x_set_automatic(&a->c.adrc2x); break;
        case CX_PIDF1X: adrc_q15pidf1x_set_automatic(&a->c.pidf1x); break;
        default: adrc_q15pidf2x_set_automatic(&a->c.pidf2x); break;
      }
      return 0;
    case CX_EV_APPLY: {
      anyx_set s;
      const adrc_limits_d l = limits(CX_UMAX_B, CX_RATE_B);
      (void)design_x(a->kind, &s, CX_TSETTLE_B(a->kind), CX_H(a->kind), &l); /* apply returns its status again */
      return (int)apply(a, &s);
    }
    case CX_EV_APPLIED:
      switch (a->kind) {
        case CX_ADRC1X: adrc_q15adrc1x_set_applied_command(&a->c.adrc1x, arg); break;
        case CX_ADRC2X: adrc_q15adrc2x_set_applied_command(&a->c.adrc2x, arg); break;
        case CX_PIDF1X: adrc_q15pidf1x_set_applied_command(&a->c.pidf1x, arg); break;
        default: adrc_q15pidf2x_set_applied_command(&a->c.pidf2x, arg); break;
      }
      return 0;
    default:
      switch (a->kind) {
        case CX_ADRC1X: adrc_q15adrc1x_clear_saturation(&a->c.adrc1x); break;
        case CX_ADRC2X: adrc_q15adrc2x_clear_saturation(&a->c.adrc2x); break;
        case CX_PIDF1X: adrc_q15pidf1x_clear_saturation(&a->c.pidf1x); break;
        default: adrc_q15pidf2x_clear_saturation(&a->c.pidf2x); break;
      }
      return 0;
  }
}

/* The standard types (order 2) refuse an extended set: init_from_set leaves
 * the controller unconfigured (its commands 0), apply changes no byte. */
static void standard_refuses(int kind, const anyx_set* ext) {
  union {
    adrc_q15adrc2 adrc2;
    adrc_q15pidf2 pidf2;
  } c, copy;
  anyx_set standard;
  const adrc_limits_d l = limits(CX_UMAX_A, 0.0);
  const int pidf = CX_IS_PIDF(kind);
  int k;
  memset(&c, 0, sizeof c);
  EXPECT_EQ(kind, "standard init_from_set(extended set)",
            pidf ? adrc_q15pidf2_init_from_set(&c.pidf2, &ext->pidf2x)
                 : adrc_q15adrc2_init_from_set(&c.adrc2, &ext->adrc2x),
            ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
  for (k = 0; k < 10; ++k) { /* unconfigured: its commands 0 */
    EXPECT_EQ(kind, "refused init: step",
              pidf ? adrc_q15pidf2_step(&c.pidf2, 8000, -3000) : adrc_q15adrc2_step(&c.adrc2, 8000, -3000), 0);
  }
  EXPECT_EQ(kind, "refused init: applied command",
            pidf ? adrc_q15pidf2_applied_command(&c.pidf2) : adrc_q15adrc2_applied_command(&c.adrc2), 0);
  EXPECT_EQ(kind, "refused init: manual",
            pidf ? adrc_q15pidf2_is_manual(&c.pidf2) : adrc_q15adrc2_is_manual(&c.adrc2), 0);
  /* A standard set (Tset 5 s at h = 1 ms), running; then apply(extended set): refused, no byte changed. */
  EXPECT_EQ(kind, "standard design", design_standard(kind, &standard, 5.0, 1e-3, &l), ADRC_STATUS_OK);
  EXPECT_EQ(kind, "standard set is not extended", set_extended(kind, &standard), 0);
  EXPECT_EQ(kind, "standard init_from_set(standard set)",
            pidf ? adrc_q15pidf2_init_from_set(&c.pidf2, &standard.pidf2x)
                 : adrc_q15adrc2_init_from_set(&c.adrc2, &standard.adrc2x),
            ADRC_STATUS_OK);
  for (k = 0; k < 100; ++k) {
    if (pidf) {
      (void)adrc_q15pidf2_step(&c.pidf2, 8000, (int16_t)(k * 40));
    } else {
      (void)adrc_q15adrc2_step(&c.adrc2, 8000, (int16_t)(k * 40));
    }
  }
  memcpy(&copy, &c, sizeof c);
  EXPECT_EQ(kind, "standard apply(extended set)",
            pidf ? adrc_q15pidf2_apply(&c.pidf2, &ext->pidf2x) : adrc_q15adrc2_apply(&c.adrc2, &ext->adrc2x),
            ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
  EXPECT_EQ(kind, "refused apply changed bytes", memcmp(&copy, &c, sizeof c) != 0, 0);
}

/* The order-1 PIDF of raw gains with kp Y/U = 1500: an extended set of order 1. */
static void order1_extended_set(void) {
  adrc_pidf_gains g;
  adrc_q15pidf1_set s;
  adrc_q15pidf1 standard;
  adrc_q15pidf1x x;
  const adrc_limits_d l = limits(CX_UMAX_A, 0.0);
  g.kp = CX_BIG_KP;
  g.ki = CX_BIG_KI;
  g.kd = 0.0;
  g.tf_s = CX_BIG_TF;
  g.d = 0.0;
  g.b = 1.0;
  EXPECT_EQ(CX_PIDF1X, "big-kp design",
            adrc_q15pidf1x_design_gains(&s, &g, 1e-3, &kScaling, &l, ADRC_ANTI_WINDUP_TRACKING), ADRC_STATUS_OK);
  EXPECT_EQ(CX_PIDF1X, "big-kp set_extended", adrc_q15pidf1_set_extended(&s), cx_ref_needs_extended(CX_PIDF1X, 1));
  EXPECT_EQ(CX_PIDF1X, "big-kp set needs the extended precision", cx_ref_needs_extended(CX_PIDF1X, 1), 1);
  EXPECT_EQ(CX_PIDF1X, "standard init_from_set(big-kp set)", adrc_q15pidf1_init_from_set(&standard, &s),
            ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
  EXPECT_EQ(CX_PIDF1X, "x init_from_set(big-kp set)", adrc_q15pidf1x_init_from_set(&x, &s), ADRC_STATUS_OK);
  EXPECT_EQ(CX_PIDF1X, "x init_gains(big-kp)",
            adrc_q15pidf1x_init_gains(&x, &g, 1e-3, &kScaling, &l, ADRC_ANTI_WINDUP_TRACKING), ADRC_STATUS_OK);
  memset(&s, 0, sizeof s); /* no design filled it */
  EXPECT_EQ(CX_PIDF1X, "set_extended(zeroed set)", adrc_q15pidf1_set_extended(&s), 0);
  EXPECT_EQ(CX_PIDF1X, "x init_from_set(zeroed set)", adrc_q15pidf1x_init_from_set(&x, &s), ADRC_STATUS_NOT_A_SET);
}

static uint32_t fnv1a(uint32_t h, const void* p, size_t n) {
  const unsigned char* b = (const unsigned char*)p;
  size_t i;
  for (i = 0; i < n; ++i) h = (h ^ b[i]) * 16777619u;
  return h;
}

/* Plant per order (b0 = 1): order 1 y' = u - y; order 2 y'' = u - 2 y' - y;
 * explicit Euler at h in float. */
typedef struct plant { float y, v; } plant;
static void plant_step(plant* p, int order, float u, float h) {
  if (order == 1) {
    p->y += h * (u - p->y);
  } else {
    p->y += h * p->v;
    p->v += h * (u - 2.0f * p->v - p->y);
  }
}
static int16_t q15_of(float v, double full_scale) {
  float x = v / (float)full_scale * 32768.0f;
  if (x > 32767.0f) x = 32767.0f;
  if (x < -32768.0f) x = -32768.0f;
  return (int16_t)(x < 0.0f ? x - 0.5f : x + 0.5f);
}

/* 1 when two sets drive the x kind's controller alike: two controllers,
 * one from each, stepped with the same samples for 200 ticks, give the same
 * commands and flags (sets are compared by what they do: their padding
 * bytes are unspecified, so memcmp of two sets says nothing). */
static int same_behaviour(int kind, const anyx_set* first, const anyx_set* second) {
  static anyx a, b;
  int k;
  a.kind = kind;
  b.kind = kind;
  if (init_from_set(&a, first) != ADRC_STATUS_OK || init_from_set(&b, second) != ADRC_STATUS_OK) return 0;
  for (k = 0; k < 200; ++k) {
    const int16_t r = (int16_t)(k < 100 ? 12000 : -6000), y = (int16_t)((k * 97) % 20000 - 10000);
    if (step(&a, r, y, 0, 0) != step(&b, r, y, 0, 0) || flags(&a) != flags(&b)) return 0;
  }
  return 1;
}

/* One kind: the set checks, then the closed loop; returns its hash. */
static uint32_t run_case(int kind) {
  static anyx a;
  anyx_set s, s_standard;
  plant p = {0.0f, 0.0f};
  const int order = CX_ORDER(kind), failures_before = failures_total;
  const adrc_limits_d la = limits(CX_UMAX_A, 0.0);
  const float h = (float)CX_H(kind);
  uint32_t hash = 2166136261u;
  int k, mismatches = 0, rate_bound = 0, limit_bound = 0, moves = 0, st, st_ref;
  int16_t last_u = 0;
  a.kind = kind;
  /* The set: the x type's design is the standard type's, X_set_extended says which it needs. */
  EXPECT_EQ(kind, "design A", design_x(kind, &s, CX_TSETTLE_A(kind), CX_H(kind), &la), ADRC_STATUS_OK);
  EXPECT_EQ(kind, "standard design A", design_standard(kind, &s_standard, CX_TSETTLE_A(kind), CX_H(kind), &la),
            ADRC_STATUS_OK);
  EXPECT_EQ(kind, "x design drives another controller than the standard one", same_behaviour(kind, &s, &s_standard), 1);
  EXPECT_EQ(kind, "set_extended(A)", set_extended(kind, &s), cx_ref_needs_extended(kind, 0));
  EXPECT_EQ(kind, "A's precision (extended for order 2)", set_extended(kind, &s), order == 2);
  if (order == 2) standard_refuses(kind, &s);
  /* Start: order 2 by init_from_set, order 1 by X_init (both paths reach design A). */
  st = order == 2 ? (int)init_from_set(&a, &s) : (int)init_direct(&a);
  st_ref = cx_ref_init(kind);
  EXPECT_EQ(kind, "init status (C++)", st, st_ref);
  EXPECT_EQ(kind, "init status", st, ADRC_STATUS_OK);
  if (st != ADRC_STATUS_OK) return hash;
  for (k = 0; k < CX_TICKS; ++k) {
    const float r_value = k < CX_TICK_REFERENCE ? 1.0f : -0.5f;
    const int16_t r = q15_of(r_value, CX_Y_FS), y = q15_of(p.y, CX_Y_FS);
    const int ff = k >= CX_TICK_FF_START && k < CX_TICK_FF_END;
    const int16_t u_ff = q15_of(0.2f, CX_U_FS);
    int ev = -1, fl, fl_ref, lo, hi, max_step, automatic;
    int16_t u, last, u_ref;
    float u_plant;
    if (k == CX_TICK_LIMITS) ev = CX_EV_LIMITS;
    if (k == CX_TICK_MANUAL) ev = CX_EV_MANUAL;
    if (k == CX_TICK_AUTOMATIC) ev = CX_EV_AUTOMATIC;
    if (k == CX_TICK_APPLY) ev = CX_EV_APPLY;
    if (k == CX_TICK_CLEAR) ev = CX_EV_CLEAR;
    if (ev >= 0) {
      const int16_t arg = q15_of(0.3f * (float)CX_U_FS, CX_U_FS); /* set_manual's command */
      st = event(&a, ev, arg);
      st_ref = cx_ref_event(kind, ev, arg);
      EXPECT_EQ(kind, "event status (C++)", st, st_ref);
      EXPECT_EQ(kind, "event status", st, 0);
    }
    last = applied(&a);
    automatic = (flags(&a) & 2) == 0;
    lo = cx_ref_u_min(kind);
    hi = cx_ref_u_max(kind);
    max_step = cx_ref_max_step(kind);
    u = step(&a, r, y, ff, u_ff);
    u_ref = (int16_t)cx_ref_step(kind, r, y, ff, u_ff);
    fl = flags(&a);
    fl_ref = cx_ref_flags(kind);
    if (u != u_ref || fl != fl_ref || applied(&a) != u || applied(&a) != cx_ref_applied_command(kind)) {
      if (mismatches++ == 0) {
        printf("FAIL %s tick %d: C %d flags %d applied %d, C++ %d flags %d applied %d\n", kNames[kind], k, u, fl,
               applied(&a), u_ref, fl_ref, cx_ref_applied_command(kind));
      }
      ++failures_total;
    }
    if (u < lo || u > hi) fail(kNames[kind], "output outside the limits", u, u < lo ? lo : hi);
    if (automatic && max_step != 0 && last >= lo && last <= hi) {
      if (abs(u - last) > max_step) fail(kNames[kind], "output moved by more than max_step", abs(u - last), max_step);
      if (abs(u - last) == max_step) ++rate_bound;
    }
    if (u == lo || u == hi) ++limit_bound;
    if (u != last_u) ++moves;
    last_u = u;
    if ((k >= CX_TICK_MANUAL && k < CX_TICK_AUTOMATIC) != ((fl & 2) != 0)) fail(kNames[kind], "manual flag", fl, k);
    hash = fnv1a(hash, &u, sizeof u);
    hash = fnv1a(hash, &fl, sizeof fl);
    u_plant = (float)u / 32768.0f * (float)CX_U_FS;
    if (k == CX_TICK_APPLIED) { /* an external limit: 90 % of the command reached the plant */
      const int16_t reported = (int16_t)(u * 9 / 10);
      (void)event(&a, CX_EV_APPLIED, reported);
      (void)cx_ref_event(kind, CX_EV_APPLIED, reported);
      EXPECT_EQ(kind, "applied command after set_applied_command", applied(&a), reported);
      EXPECT_EQ(kind, "applied command after set_applied_command (C++)", cx_ref_applied_command(kind), reported);
      u_plant = (float)reported / 32768.0f * (float)CX_U_FS;
    }
    plant_step(&p, order, u_plant, h);
  }
  /* The loop did what it is for: the command moved, the rate limit and the magnitude limit acted. */
  if (moves < 100) fail(kNames[kind], "ticks where the command moved", moves, 100);
  if (rate_bound == 0) fail(kNames[kind], "ticks at the rate limit", rate_bound, 1);
  if (limit_bound == 0) fail(kNames[kind], "ticks at the magnitude limit", limit_bound, 1);
  printf("%s %s: %d ticks, y(end) %.6f, %d at the rate limit, %d at a bound, hash 0x%08lx\n",
         failures_total == failures_before ? "ok  " : "FAIL", kNames[kind], CX_TICKS, (double)p.y, rate_bound,
         limit_bound, (unsigned long)hash);
  return hash;
}

int main(void) {
  uint32_t hash = 2166136261u;
  int kind;
  for (kind = 0; kind < CX_KINDS; ++kind) {
    const uint32_t h = run_case(kind);
    hash = fnv1a(hash, &h, sizeof h);
  }
  order1_extended_set();
  printf("c_api_extended: %d failures, hash 0x%08lx\n", failures_total, (unsigned long)hash);
  return failures_total == 0 ? 0 : 1;
}
