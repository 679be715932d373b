/* tests/c_api/c_api_scenario.c: the C API from C99 in closed loop, stepped
 * in lockstep with the same controller through the C++ API
 * (c_api_reference.cpp) and compared bit for bit, tick by tick: the command
 * and the flags (fault or saturated, manual). One plant (simulated here, in
 * float) is driven by the C API's command. Per case (kind x how it was
 * initialised) 3500 ticks at h = 1 ms with limits, a rate limit, manual
 * mode and back, a bumpless re-tune (apply), feed-forward, an externally
 * applied command, and for float a NaN measurement (fault); failed calls
 * (a failed set, invalid limits) in between must change nothing. Then the
 * refused configurations and the status strings. Runs on the host (gcc and
 * clang, -std=c99 -Wall -Wextra -Wpedantic -Werror) and in the firmware. */
#include <math.h>
#include <string.h>

#include "adrc/adrc.h"
#include "c_api_reference.h"
#include "c_api_sets.h" /* generated at build time: the sets precomputed on the build host */


/* Text without stdio (the firmware links no printf): a line buffer. */
typedef struct text { char s[200]; size_t n; } text;
static void put(text* t, const char* s) {
  while (*s != '\0' && t->n + 1 < sizeof t->s) t->s[t->n++] = *s++;
  t->s[t->n] = '\0';
}
static void put_int(text* t, long v) {
  char digits[24];
  int i = 0;
  unsigned long m = v < 0 ? 0ul - (unsigned long)v : (unsigned long)v;
  if (v < 0) put(t, "-");
  do {
    digits[i++] = (char)('0' + (int)(m % 10u));
    m /= 10u;
  } while (m != 0u);
  while (i > 0) {
    char c[2];
    c[0] = digits[--i];
    c[1] = '\0';
    put(t, c);
  }
}
static void put_hex(text* t, uint32_t v) {
  char c[11];
  int i;
  c[0] = '0';
  c[1] = 'x';
  for (i = 0; i < 8; ++i) c[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 0xFu];
  c[10] = '\0';
  put(t, c);
}
static void put_float(text* t, float v) { /* the bits, and the value in millionths */
  uint32_t bits;
  memcpy(&bits, &v, sizeof bits);
  put_hex(t, bits);
  put(t, " (");
  put_int(t, v == v ? (long)(v * 1e6f) : 0);
  put(t, "e-6)");
}
static void start(text* t, const char* a, const char* b, const char* c) {
  t->n = 0;
  t->s[0] = '\0';
  put(t, a);
  put(t, b);
  put(t, " ");
  put(t, c);
}

enum { kTicks = 3500 };
enum source { SRC_SET, SRC_INIT, SRC_EMITTED, SRC_GAINS_SET, SRC_GAINS_INIT };

/* One controller of any kind, through the C API. */
typedef struct any {
  int kind;
  union {
    adrc_adrc1f adrc1f;
    adrc_adrc2f adrc2f;
    adrc_pidf1f pidf1f;
    adrc_pidf2f pidf2f;
    adrc_q15adrc1 q15adrc1;
    adrc_q15adrc2 q15adrc2;
    adrc_q15pidf1 q15pidf1;
    adrc_q15pidf2 q15pidf2;
  } c;
} any;

static adrc_design design_a(int n) {
  adrc_design d;
  d.order = n;
  d.settling_time_s = SCN_TSETTLE_A(n);
  d.observer_factor = SCN_G;
  d.b0 = SCN_B0(n);
  return d;
}
static adrc_design design_b(int n) {
  adrc_design d = design_a(n);
  d.settling_time_s = SCN_TSETTLE_B(n);
  return d;
}
static adrc_pidf_gains gains(int n) {
  adrc_pidf_gains g;
  g.kp = SCN_KP(n);
  g.ki = SCN_KI(n);
  g.kd = SCN_KD(n);
  g.tf_s = SCN_TF(n);
  g.d = SCN_D(n);
  g.b = SCN_BW;
  return g;
}
static adrc_limits_f limits_a_f(void) {
  adrc_limits_f l = adrc_limits_f_none();
  l.u_min = (float)-SCN_UMAX_A;
  l.u_max = (float)SCN_UMAX_A;
  return l;
}
static adrc_limits_f limits_b_f(void) {
  adrc_limits_f l;
  l.u_min = (float)-SCN_UMAX_B;
  l.u_max = (float)SCN_UMAX_B;
  l.rate_per_s = (float)SCN_RATE_B;
  return l;
}
static adrc_limits_d limits_a_d(void) {
  adrc_limits_d l = adrc_limits_d_none();
  l.u_min = -SCN_UMAX_A;
  l.u_max = SCN_UMAX_A;
  return l;
}
static adrc_limits_d limits_b_d(void) {
  adrc_limits_d l;
  l.u_min = -SCN_UMAX_B;
  l.u_max = SCN_UMAX_B;
  l.rate_per_s = SCN_RATE_B;
  return l;
}
static adrc_pidf_options_f options(adrc_limits_f limits) {
  adrc_pidf_options_f o = adrc_pidf_options_default();
  o.limits = limits;
  return o;
}
static const adrc_q15_scaling kScaling = {SCN_Y_FS, SCN_U_FS};

/* The C API's calls, by kind. A set of every kind, for design / init_from_set / apply. */
typedef union any_set {
  adrc_adrc1f_set adrc1f;
  adrc_adrc2f_set adrc2f;
  adrc_pidf1f_set pidf1f;
  adrc_pidf2f_set pidf2f;
  adrc_q15adrc1_set q15adrc1;
  adrc_q15adrc2_set q15adrc2;
  adrc_q15pidf1_set q15pidf1;
  adrc_q15pidf2_set q15pidf2;
} any_set;

/* design: which = 0 design A with A's limits, 1 design A with B's limits,
 * 2 design B with B's limits, 3 the raw gains with A's limits. */
static adrc_status design(int kind, any_set* s, int which) {
  const int n = C_API_ORDER(kind);
  const adrc_design d = which == 2 ? design_b(n) : design_a(n);
  const adrc_limits_f lf = which == 0 || which == 3 ? limits_a_f() : limits_b_f();
  const adrc_limits_d ld = which == 0 || which == 3 ? limits_a_d() : limits_b_d();
  const adrc_pidf_options_f o = options(lf);
  const adrc_pidf_gains g = gains(n);
  switch (kind) {
    case C_API_ADRC1F: return adrc_adrc1f_design(&s->adrc1f, &d, SCN_H, &lf);
    case C_API_ADRC2F: return adrc_adrc2f_design(&s->adrc2f, &d, SCN_H, &lf);
    case C_API_PIDF1F:
      return which == 3 ? adrc_pidf1f_design_gains(&s->pidf1f, &g, SCN_H, &o) : adrc_pidf1f_design(&s->pidf1f, &d, SCN_H, &o);
    case C_API_PIDF2F:
      return which == 3 ? adrc_pidf2f_design_gains(&s->pidf2f, &g, SCN_H, &o) : adrc_pidf2f_design(&s->pidf2f, &d, SCN_H, &o);
    case C_API_Q15ADRC1: return adrc_q15adrc1_design(&s->q15adrc1, &d, SCN_H, &kScaling, &ld);
    case C_API_Q15ADRC2: return adrc_q15adrc2_design(&s->q15adrc2, &d, SCN_H, &kScaling, &ld);
    case C_API_Q15PIDF1:
      return which == 3 ? adrc_q15pidf1_design_gains(&s->q15pidf1, &g, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING)
                        : adrc_q15pidf1_design(&s->q15pidf1, &d, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING);
    default:
      return which == 3 ? adrc_q15pidf2_design_gains(&s->q15pidf2, &g, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING)
                        : adrc_q15pidf2_design(&s->q15pidf2, &d, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING);
  }
}

static adrc_status init_from_set(any* a, const any_set* s) {
  switch (a->kind) {
    case C_API_ADRC1F: return adrc_adrc1f_init_from_set(&a->c.adrc1f, &s->adrc1f);
    case C_API_ADRC2F: return adrc_adrc2f_init_from_set(&a->c.adrc2f, &s->adrc2f);
    case C_API_PIDF1F: return adrc_pidf1f_init_from_set(&a->c.pidf1f, &s->pidf1f);
    case C_API_PIDF2F: return adrc_pidf2f_init_from_set(&a->c.pidf2f, &s->pidf2f);
    case C_API_Q15ADRC1: return adrc_q15adrc1_init_from_set(&a->c.q15adrc1, &s->q15adrc1);
    case C_API_Q15ADRC2: return adrc_q15adrc2_init_from_set(&a->c.q15adrc2, &s->q15adrc2);
    case C_API_Q15PIDF1: return adrc_q15pidf1_init_from_set(&a->c.q15pidf1, &s->q15pidf1);
    default: return adrc_q15pidf2_init_from_set(&a->c.q15pidf2, &s->q15pidf2);
  }
}

static adrc_status apply(any* a, const any_set* s) {
  switch (a->kind) {
    case C_API_ADRC1F: return adrc_adrc1f_apply(&a->c.adrc1f, &s->adrc1f);
    case C_API_ADRC2F: return adrc_adrc2f_apply(&a->c.adrc2f, &s->adrc2f);
    case C_API_PIDF1F: return adrc_pidf1f_apply(&a->c.pidf1f, &s->pidf1f);
    case C_API_PIDF2F: return adrc_pidf2f_apply(&a->c.pidf2f, &s->pidf2f);
    case C_API_Q15ADRC1: return adrc_q15adrc1_apply(&a->c.q15adrc1, &s->q15adrc1);
    case C_API_Q15ADRC2: return adrc_q15adrc2_apply(&a->c.q15adrc2, &s->q15adrc2);
    case C_API_Q15PIDF1: return adrc_q15pidf1_apply(&a->c.q15pidf1, &s->q15pidf1);
    default: return adrc_q15pidf2_apply(&a->c.q15pidf2, &s->q15pidf2);
  }
}

/* init from the set designed on the build host (c_api_sets.h, const: in flash). */
static adrc_status init_emitted(any* a) {
  switch (a->kind) {
    case C_API_ADRC1F: return adrc_adrc1f_init_from_set(&a->c.adrc1f, &c_api_emitted_adrc1f);
    case C_API_ADRC2F: return adrc_adrc2f_init_from_set(&a->c.adrc2f, &c_api_emitted_adrc2f);
    case C_API_PIDF1F: return adrc_pidf1f_init_from_set(&a->c.pidf1f, &c_api_emitted_pidf1f);
    case C_API_PIDF2F: return adrc_pidf2f_init_from_set(&a->c.pidf2f, &c_api_emitted_pidf2f);
    case C_API_Q15ADRC1: return adrc_q15adrc1_init_from_set(&a->c.q15adrc1, &c_api_emitted_q15adrc1);
    case C_API_Q15ADRC2: return adrc_q15adrc2_init_from_set(&a->c.q15adrc2, &c_api_emitted_q15adrc2);
    case C_API_Q15PIDF1: return adrc_q15pidf1_init_from_set(&a->c.q15pidf1, &c_api_emitted_q15pidf1);
    default: return adrc_q15pidf2_init_from_set(&a->c.q15pidf2, &c_api_emitted_q15pidf2);
  }
}

/* init straight from the design (or the gains), with A's limits. */
static adrc_status init_direct(any* a, int from_gains) {
  const int n = C_API_ORDER(a->kind);
  const adrc_design d = design_a(n);
  const adrc_limits_f lf = limits_a_f();
  const adrc_limits_d ld = limits_a_d();
  const adrc_pidf_options_f o = options(lf);
  const adrc_pidf_gains g = gains(n);
  switch (a->kind) {
    case C_API_ADRC1F: return adrc_adrc1f_init(&a->c.adrc1f, &d, SCN_H, &lf);
    case C_API_ADRC2F: return adrc_adrc2f_init(&a->c.adrc2f, &d, SCN_H, &lf);
    case C_API_PIDF1F:
      return from_gains ? adrc_pidf1f_init_gains(&a->c.pidf1f, &g, SCN_H, &o) : adrc_pidf1f_init(&a->c.pidf1f, &d, SCN_H, &o);
    case C_API_PIDF2F:
      return from_gains ? adrc_pidf2f_init_gains(&a->c.pidf2f, &g, SCN_H, &o) : adrc_pidf2f_init(&a->c.pidf2f, &d, SCN_H, &o);
    case C_API_Q15ADRC1: return adrc_q15adrc1_init(&a->c.q15adrc1, &d, SCN_H, &kScaling, &ld);
    case C_API_Q15ADRC2: return adrc_q15adrc2_init(&a->c.q15adrc2, &d, SCN_H, &kScaling, &ld);
    case C_API_Q15PIDF1:
      return from_gains ? adrc_q15pidf1_init_gains(&a->c.q15pidf1, &g, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING)
                        : adrc_q15pidf1_init(&a->c.q15pidf1, &d, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING);
    default:
      return from_gains ? adrc_q15pidf2_init_gains(&a->c.q15pidf2, &g, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING)
                        : adrc_q15pidf2_init(&a->c.q15pidf2, &d, SCN_H, &kScaling, &ld, ADRC_ANTI_WINDUP_TRACKING);
  }
}

/* One tick; Q15 values travel as floats holding the raw integer (exact). */
static float step(any* a, float r, float y, int ff, float u_ff) {
  const int16_t qr = (int16_t)r, qy = (int16_t)y, qf = (int16_t)u_ff;
  switch (a->kind) {
    case C_API_ADRC1F: return ff ? adrc_adrc1f_step_ff(&a->c.adrc1f, r, y, u_ff) : adrc_adrc1f_step(&a->c.adrc1f, r, y);
    case C_API_ADRC2F: return ff ? adrc_adrc2f_step_ff(&a->c.adrc2f, r, y, u_ff) : adrc_adrc2f_step(&a->c.adrc2f, r, y);
    case C_API_PIDF1F: return ff ? adrc_pidf1f_step_ff(&a->c.pidf1f, r, y, u_ff) : adrc_pidf1f_step(&a->c.pidf1f, r, y);
    case C_API_PIDF2F: return ff ? adrc_pidf2f_step_ff(&a->c.pidf2f, r, y, u_ff) : adrc_pidf2f_step(&a->c.pidf2f, r, y);
    case C_API_Q15ADRC1:
      return (float)(ff ? adrc_q15adrc1_step_ff(&a->c.q15adrc1, qr, qy, qf) : adrc_q15adrc1_step(&a->c.q15adrc1, qr, qy));
    case C_API_Q15ADRC2:
      return (float)(ff ? adrc_q15adrc2_step_ff(&a->c.q15adrc2, qr, qy, qf) : adrc_q15adrc2_step(&a->c.q15adrc2, qr, qy));
    case C_API_Q15PIDF1:
      return (float)(ff ? adrc_q15pidf1_step_ff(&a->c.q15pidf1, qr, qy, qf) : adrc_q15pidf1_step(&a->c.q15pidf1, qr, qy));
    default:
      return (float)(ff ? adrc_q15pidf2_step_ff(&a->c.q15pidf2, qr, qy, qf) : adrc_q15pidf2_step(&a->c.q15pidf2, qr, qy));
  }
}

static int flags(const any* a) {
  switch (a->kind) {
    case C_API_ADRC1F: return (adrc_adrc1f_fault(&a->c.adrc1f) ? 1 : 0) | (adrc_adrc1f_is_manual(&a->c.adrc1f) ? 2 : 0);
    case C_API_ADRC2F: return (adrc_adrc2f_fault(&a->c.adrc2f) ? 1 : 0) | (adrc_adrc2f_is_manual(&a->c.adrc2f) ? 2 : 0);
    case C_API_PIDF1F: return (adrc_pidf1f_fault(&a->c.pidf1f) ? 1 : 0) | (adrc_pidf1f_is_manual(&a->c.pidf1f) ? 2 : 0);
    case C_API_PIDF2F: return (adrc_pidf2f_fault(&a->c.pidf2f) ? 1 : 0) | (adrc_pidf2f_is_manual(&a->c.pidf2f) ? 2 : 0);
    case C_API_Q15ADRC1:
      return (adrc_q15adrc1_saturated(&a->c.q15adrc1) ? 1 : 0) | (adrc_q15adrc1_is_manual(&a->c.q15adrc1) ? 2 : 0);
    case C_API_Q15ADRC2:
      return (adrc_q15adrc2_saturated(&a->c.q15adrc2) ? 1 : 0) | (adrc_q15adrc2_is_manual(&a->c.q15adrc2) ? 2 : 0);
    case C_API_Q15PIDF1:
      return (adrc_q15pidf1_saturated(&a->c.q15pidf1) ? 1 : 0) | (adrc_q15pidf1_is_manual(&a->c.q15pidf1) ? 2 : 0);
    default:
      return (adrc_q15pidf2_saturated(&a->c.q15pidf2) ? 1 : 0) | (adrc_q15pidf2_is_manual(&a->c.q15pidf2) ? 2 : 0);
  }
}

static float applied(const any* a) {
  switch (a->kind) {
    case C_API_ADRC1F: return adrc_adrc1f_applied_command(&a->c.adrc1f);
    case C_API_ADRC2F: return adrc_adrc2f_applied_command(&a->c.adrc2f);
    case C_API_PIDF1F: return adrc_pidf1f_applied_command(&a->c.pidf1f);
    case C_API_PIDF2F: return adrc_pidf2f_applied_command(&a->c.pidf2f);
    case C_API_Q15ADRC1: return (float)adrc_q15adrc1_applied_command(&a->c.q15adrc1);
    case C_API_Q15ADRC2: return (float)adrc_q15adrc2_applied_command(&a->c.q15adrc2);
    case C_API_Q15PIDF1: return (float)adrc_q15pidf1_applied_command(&a->c.q15pidf1);
    default: return (float)adrc_q15pidf2_applied_command(&a->c.q15pidf2);
  }
}

/* An event through the C API (the same as c_api_ref_event). */
static int event(any* a, int ev, float arg) {
  any_set s;
  const int16_t q = (int16_t)arg;
  switch (ev) {
    case C_API_EV_LIMITS: {
      if (C_API_IS_Q15(a->kind)) {
        const adrc_limits_d ld = limits_b_d();
        adrc_q15_limits l;
        const adrc_status st = adrc_q15_limits_design(&l, &ld, &kScaling, SCN_H);
        if (st != ADRC_STATUS_OK) return (int)st;
        switch (a->kind) {
          case C_API_Q15ADRC1: return (int)adrc_q15adrc1_set_limits(&a->c.q15adrc1, &l);
          case C_API_Q15ADRC2: return (int)adrc_q15adrc2_set_limits(&a->c.q15adrc2, &l);
          case C_API_Q15PIDF1: return (int)adrc_q15pidf1_set_limits(&a->c.q15pidf1, &l);
          default: return (int)adrc_q15pidf2_set_limits(&a->c.q15pidf2, &l);
        }
      }
      const adrc_limits_f l = limits_b_f();
      switch (a->kind) {
        case C_API_ADRC1F: return (int)adrc_adrc1f_set_limits(&a->c.adrc1f, &l);
        case C_API_ADRC2F: return (int)adrc_adrc2f_set_limits(&a->c.adrc2f, &l);
        case C_API_PIDF1F: return (int)adrc_pidf1f_set_limits(&a->c.pidf1f, &l);
        default: return (int)adrc_pidf2f_set_limits(&a->c.pidf2f, &l);
      }
    }
    case C_API_EV_RETUNE: {
      const adrc_status st = design(a->kind, &s, 2);
      return st != ADRC_STATUS_OK ? (int)st : (int)apply(a, &s);
    }
    case C_API_EV_MANUAL:
      switch (a->kind) {
        case C_API_ADRC1F: adrc_adrc1f_set_manual(&a->c.adrc1f, arg); break;
        case C_API_ADRC2F: adrc_adrc2f_set_manual(&a->c.adrc2f, arg); break;
        case C_API_PIDF1F: adrc_pidf1f_set_manual(&a->c.pidf1f, arg); break;
        case C_API_PIDF2F: adrc_pidf2f_set_manual(&a->c.pidf2f, arg); break;
        case C_API_Q15ADRC1: adrc_q15adrc1_set_manual(&a->c.q15adrc1, q); break;
        case C_API_Q15ADRC2: adrc_q15adrc2_set_manual(&a->c.q15adrc2, q); break;
        case C_API_Q15PIDF1: adrc_q15pidf1_set_manual(&a->c.q15pidf1, q); break;
        default: adrc_q15pidf2_set_manual(&a->c.q15pidf2, q); break;
      }
      return 0;
    case C_API_EV_AUTOMATIC:
      switch (a->kind) {
        case C_API_ADRC1F: adrc_adrc1f_set_automatic(&a->c.adrc1f); break;
        case C_API_ADRC2F: adrc_adrc2f_set_automatic(&a->c.adrc2f); break;
        case C_API_PIDF1F: adrc_pidf1f_set_automatic(&a->c.pidf1f); break;
        case C_API_PIDF2F: adrc_pidf2f_set_automatic(&a->c.pidf2f); break;
        case C_API_Q15ADRC1: adrc_q15adrc1_set_automatic(&a->c.q15adrc1); break;
        case C_API_Q15ADRC2: adrc_q15adrc2_set_automatic(&a->c.q15adrc2); break;
        case C_API_Q15PIDF1: adrc_q15pidf1_set_automatic(&a->c.q15pidf1); break;
        default: adrc_q15pidf2_set_automatic(&a->c.q15pidf2); break;
      }
      return 0;
    case C_API_EV_APPLIED:
      switch (a->kind) {
        case C_API_ADRC1F: adrc_adrc1f_set_applied_command(&a->c.adrc1f, arg); break;
        case C_API_ADRC2F: adrc_adrc2f_set_applied_command(&a->c.adrc2f, arg); break;
        case C_API_PIDF1F: adrc_pidf1f_set_applied_command(&a->c.pidf1f, arg); break;
        case C_API_PIDF2F: adrc_pidf2f_set_applied_command(&a->c.pidf2f, arg); break;
        case C_API_Q15ADRC1: adrc_q15adrc1_set_applied_command(&a->c.q15adrc1, q); break;
        case C_API_Q15ADRC2: adrc_q15adrc2_set_applied_command(&a->c.q15adrc2, q); break;
        case C_API_Q15PIDF1: adrc_q15pidf1_set_applied_command(&a->c.q15pidf1, q); break;
        default: adrc_q15pidf2_set_applied_command(&a->c.q15pidf2, q); break;
      }
      return 0;
    default: /* C_API_EV_CLEAR */
      switch (a->kind) {
        case C_API_ADRC1F: adrc_adrc1f_clear_fault(&a->c.adrc1f); break;
        case C_API_ADRC2F: adrc_adrc2f_clear_fault(&a->c.adrc2f); break;
        case C_API_PIDF1F: adrc_pidf1f_clear_fault(&a->c.pidf1f); break;
        case C_API_PIDF2F: adrc_pidf2f_clear_fault(&a->c.pidf2f); break;
        case C_API_Q15ADRC1: adrc_q15adrc1_clear_saturation(&a->c.q15adrc1); break;
        case C_API_Q15ADRC2: adrc_q15adrc2_clear_saturation(&a->c.q15adrc2); break;
        case C_API_Q15PIDF1: adrc_q15pidf1_clear_saturation(&a->c.q15pidf1); break;
        default: adrc_q15pidf2_clear_saturation(&a->c.q15pidf2); break;
      }
      return 0;
  }
}

/* Calls that must fail and change nothing: a failed set through apply, and
 * (float) invalid limits. */
static int failed_calls(any* a) {
  any_set s;
  int failures = 0;
  adrc_limits_f bad = limits_b_f();
  bad.u_min = bad.u_max; /* u_min >= u_max */
  memset(&s, 0, sizeof s);
  if (apply(a, &s) != ADRC_STATUS_NOT_A_SET) ++failures; /* zeroed: no design filled it */
  if (C_API_IS_Q15(a->kind)) {
    adrc_design d = design_a(C_API_ORDER(a->kind));
    d.settling_time_s = -1.0;
    if (a->kind == C_API_Q15ADRC1) {
      const adrc_limits_d none = adrc_limits_d_none();
      if (adrc_q15adrc1_design(&s.q15adrc1, &d, SCN_H, &kScaling, &none) != ADRC_STATUS_INVALID_SETTLING_TIME) ++failures;
      /* the refused design left the set as it was: still no set */
      if (adrc_q15adrc1_apply(&a->c.q15adrc1, &s.q15adrc1) != ADRC_STATUS_NOT_A_SET) ++failures;
    }
    {
      adrc_limits_d crossed = adrc_limits_d_none();
      adrc_q15_limits l;
      adrc_status st = ADRC_STATUS_OK;
      memset(&l, 0, sizeof l);
      switch (a->kind) { /* zeroed: no design filled it */
        case C_API_Q15ADRC1: st = adrc_q15adrc1_set_limits(&a->c.q15adrc1, &l); break;
        case C_API_Q15ADRC2: st = adrc_q15adrc2_set_limits(&a->c.q15adrc2, &l); break;
        case C_API_Q15PIDF1: st = adrc_q15pidf1_set_limits(&a->c.q15pidf1, &l); break;
        default: st = adrc_q15pidf2_set_limits(&a->c.q15pidf2, &l); break;
      }
      if (st != ADRC_STATUS_NOT_A_SET) ++failures;
      crossed.u_min = 1.0;
      crossed.u_max = -1.0;
      if (adrc_q15_limits_design(&l, &crossed, &kScaling, SCN_H) != ADRC_STATUS_INVALID_LIMITS) ++failures;
      switch (a->kind) { /* the refused design left l as it was: still no limits */
        case C_API_Q15ADRC1: st = adrc_q15adrc1_set_limits(&a->c.q15adrc1, &l); break;
        case C_API_Q15ADRC2: st = adrc_q15adrc2_set_limits(&a->c.q15adrc2, &l); break;
        case C_API_Q15PIDF1: st = adrc_q15pidf1_set_limits(&a->c.q15pidf1, &l); break;
        default: st = adrc_q15pidf2_set_limits(&a->c.q15pidf2, &l); break;
      }
      if (st != ADRC_STATUS_NOT_A_SET) ++failures;
      switch (a->kind) { /* crossed raw bounds */
        case C_API_Q15ADRC1: st = adrc_q15adrc1_set_limits_q15(&a->c.q15adrc1, 100, -100, 0); break;
        case C_API_Q15ADRC2: st = adrc_q15adrc2_set_limits_q15(&a->c.q15adrc2, 100, -100, 0); break;
        case C_API_Q15PIDF1: st = adrc_q15pidf1_set_limits_q15(&a->c.q15pidf1, 100, -100, 0); break;
        default: st = adrc_q15pidf2_set_limits_q15(&a->c.q15pidf2, 100, 100, 0); break;
      }
      if (st != ADRC_STATUS_INVALID_LIMITS) ++failures;
    }
    return failures;
  }
  switch (a->kind) {
    case C_API_ADRC1F: failures += adrc_adrc1f_set_limits(&a->c.adrc1f, &bad) != ADRC_STATUS_INVALID_LIMITS; break;
    case C_API_ADRC2F: failures += adrc_adrc2f_set_limits(&a->c.adrc2f, &bad) != ADRC_STATUS_INVALID_LIMITS; break;
    case C_API_PIDF1F: failures += adrc_pidf1f_set_limits(&a->c.pidf1f, &bad) != ADRC_STATUS_INVALID_LIMITS; break;
    default: failures += adrc_pidf2f_set_limits(&a->c.pidf2f, &bad) != ADRC_STATUS_INVALID_LIMITS; break;
  }
  return failures;
}

static uint32_t fnv1a(uint32_t h, const void* p, size_t n) {
  const unsigned char* b = (const unsigned char*)p;
  size_t i;
  for (i = 0; i < n; ++i) h = (h ^ b[i]) * 16777619u;
  return h;
}

static const char* const kKindNames[C_API_KINDS] = {"adrc1f", "adrc2f", "pidf1f", "pidf2f",
                                                   "q15adrc1", "q15adrc2", "q15pidf1", "q15pidf2"};
static const char* const kSourceNames[] = {"design+init_from_set", "init", "init_from_set(host-built set)",
                                           "design_gains+init_from_set", "init_gains"};

/* Plant per order (b0 of the design): order 1 y' = 5 u - y; order 2
 * y'' = u - 2 y' - y; explicit Euler at h in float. */
typedef struct plant { float y, v; } plant;
static void plant_step(plant* p, int order, float u) {
  const float h = (float)SCN_H;
  if (order == 1) {
    p->y += h * (5.0f * u - p->y);
  } else {
    p->y += h * p->v;
    p->v += h * (u - 2.0f * p->v - p->y);
  }
}
static float q15_of(float v, double full_scale) {
  float x = v / (float)full_scale * 32768.0f;
  if (x > 32767.0f) x = 32767.0f;
  if (x < -32768.0f) x = -32768.0f;
  return (float)(int16_t)(x < 0.0f ? x - 0.5f : x + 0.5f);
}

/* One case: returns failures; its hash (printed, and folded into *total)
 * takes every command and flag. */
static int run_case(int kind, int src, void (*print)(const char*), uint32_t* total) {
  uint32_t case_hash = 2166136261u;
  uint32_t* hash = &case_hash;
  static any a; /* static: the firmware's stack stays small */
  any_set s;
  plant p = {0.0f, 0.0f};
  text line;
  int failures = 0, first_mismatch = -1, k;
  const int q15 = C_API_IS_Q15(kind), order = C_API_ORDER(kind);
  const int from_gains = src >= SRC_GAINS_SET;
  adrc_status st;
  a.kind = kind;
  if (src == SRC_SET || src == SRC_GAINS_SET) {
    st = design(kind, &s, from_gains ? 3 : 0);
    if (st == ADRC_STATUS_OK) st = init_from_set(&a, &s);
  } else if (src == SRC_EMITTED) {
    st = init_emitted(&a);
  } else {
    st = init_direct(&a, from_gains);
  }
  if ((int)st != c_api_ref_init(kind, from_gains) || st != ADRC_STATUS_OK) {
    start(&line, "FAIL ", kKindNames[kind], kSourceNames[src]);
    put(&line, ": init status ");
    put(&line, adrc_status_string(st));
    print(line.s);
    return 1;
  }
  for (k = 0; k < kTicks; ++k) {
    const float r_value = k < 2000 ? 1.0f : 0.5f;
    const float r = q15 ? q15_of(r_value, SCN_Y_FS) : r_value;
    float y = q15 ? q15_of(p.y, SCN_Y_FS) : p.y;
    const int ff = k >= 1300 && k < 1800;
    const float u_ff = q15 ? q15_of(0.2f, SCN_U_FS) : 0.2f;
    float u, u_ref, u_plant;
    int ev_c = 0, ev_ref = 0, fl, fl_ref;
    if (k == 600) { ev_c = event(&a, C_API_EV_LIMITS, 0.0f); ev_ref = c_api_ref_event(kind, C_API_EV_LIMITS, 0.0f); }
    if (k == 700) failures += failed_calls(&a);
    if (k == 900) {
      const float m = q15 ? q15_of(0.3f, SCN_U_FS) : 0.3f;
      ev_c = event(&a, C_API_EV_MANUAL, m);
      ev_ref = c_api_ref_event(kind, C_API_EV_MANUAL, m);
    }
    if (k == 1100) { ev_c = event(&a, C_API_EV_AUTOMATIC, 0.0f); ev_ref = c_api_ref_event(kind, C_API_EV_AUTOMATIC, 0.0f); }
    if (k == 1500) { ev_c = event(&a, C_API_EV_RETUNE, 0.0f); ev_ref = c_api_ref_event(kind, C_API_EV_RETUNE, 0.0f); }
    if (k == 2201) { ev_c = event(&a, C_API_EV_CLEAR, 0.0f); ev_ref = c_api_ref_event(kind, C_API_EV_CLEAR, 0.0f); }
    if (ev_c != ev_ref || ev_c != 0) {
      start(&line, "FAIL ", kKindNames[kind], kSourceNames[src]);
      put(&line, " tick ");
      put_int(&line, k);
      put(&line, ": event status ");
      put_int(&line, ev_c);
      put(&line, ", C++ ");
      put_int(&line, ev_ref);
      print(line.s);
      ++failures;
    }
    if (!q15 && k == 2200) y = NAN;
    u = step(&a, r, y, ff, u_ff);
    u_ref = c_api_ref_step(kind, r, y, ff, u_ff);
    fl = flags(&a);
    fl_ref = c_api_ref_flags(kind);
    if (memcmp(&u, &u_ref, sizeof u) != 0 || fl != fl_ref || applied(&a) != u) {
      if (first_mismatch < 0) {
        first_mismatch = k;
        start(&line, "FAIL ", kKindNames[kind], kSourceNames[src]);
        put(&line, " tick ");
        put_int(&line, k);
        put(&line, ": C ");
        put_float(&line, u);
        put(&line, " flags ");
        put_int(&line, fl);
        put(&line, ", C++ ");
        put_float(&line, u_ref);
        put(&line, " flags ");
        put_int(&line, fl_ref);
        print(line.s);
      }
      ++failures;
    }
    /* The NaN tick: the fault flag rises (float) and the command is held. */
    if (!q15 && k == 2200 && (fl & 1) == 0) {
      print("FAIL NaN measurement did not raise fault");
      ++failures;
    }
    if ((k >= 900 && k < 1100) != ((fl & 2) != 0)) {
      if (failures == 0) print("FAIL manual flag");
      ++failures;
    }
    *hash = fnv1a(*hash, &u, sizeof u);
    *hash = fnv1a(*hash, &fl, sizeof fl);
    u_plant = q15 ? u / 32768.0f * (float)SCN_U_FS : u;
    if (k == 2000) {
      /* An external limit: 90 % of the command reached the plant. */
      const float reported = q15 ? (float)(int16_t)(u * 0.9f) : u * 0.9f;
      (void)event(&a, C_API_EV_APPLIED, reported);
      (void)c_api_ref_event(kind, C_API_EV_APPLIED, reported);
      u_plant = q15 ? reported / 32768.0f * (float)SCN_U_FS : reported;
    }
    plant_step(&p, order, u_plant);
  }
  /* The loop works (a sanity check, not an accuracy test): y near the last reference 0.5. */
  if (!(p.y - 0.5f < 0.05f && p.y - 0.5f > -0.05f)) {
    start(&line, "FAIL ", kKindNames[kind], kSourceNames[src]);
    put(&line, ": y at the end is not 0.5 within 0.05: ");
    put_float(&line, p.y);
    print(line.s);
    ++failures;
  }
  start(&line, failures ? "FAIL " : "ok   ", kKindNames[kind], kSourceNames[src]);
  put(&line, ": ");
  put_int(&line, kTicks);
  put(&line, " ticks, y(end) ");
  put_float(&line, p.y);
  put(&line, ", hash ");
  put_hex(&line, *hash);
  print(line.s);
  *total = fnv1a(*total, hash, sizeof *hash);
  return failures;
}

/* Refused configurations: each with its status, and init_from_set of a failed set. */
static int refusals(void (*print)(const char*)) {
  int failures = 0;
  text line;
  adrc_adrc1f_set s1;
  adrc_adrc1f c1;
  adrc_pidf2f_set sp;
  adrc_q15adrc2_set sq;
  adrc_q15pidf1_set sqp;
  adrc_design d = design_a(1);
  adrc_pidf_gains g = gains(2);
  adrc_limits_f lf = limits_a_f();
  adrc_limits_d ld = limits_a_d();
  const adrc_design d2 = design_a(2);
  const adrc_limits_f nf = adrc_limits_f_none();
  const adrc_limits_d nd = adrc_limits_d_none();
  const adrc_pidf_options_f no = adrc_pidf_options_default();
#define EXPECT_STATUS(call, expected)                                                                   \
  do {                                                                                                  \
    const adrc_status got_ = (call);                                                                    \
    if (got_ != (expected)) {                                                                           \
      start(&line, "FAIL ", #call, ": ");                                                               \
      put(&line, adrc_status_string(got_));                                                             \
      put(&line, ", expected " #expected);                                                              \
      print(line.s);                                                                                    \
      ++failures;                                                                                       \
    }                                                                                                   \
  } while (0)
  memset(&s1, 0, sizeof s1);
  EXPECT_STATUS(adrc_adrc1f_design(&s1, &d2, SCN_H, &nf), ADRC_STATUS_ORDER_MISMATCH);
  EXPECT_STATUS(adrc_adrc1f_init_from_set(&c1, &s1), ADRC_STATUS_NOT_A_SET); /* the refused design wrote nothing */
  d.order = 3;
  EXPECT_STATUS(adrc_adrc1f_init(&c1, &d, SCN_H, &nf), ADRC_STATUS_INVALID_ORDER);
  d = design_a(1);
  d.b0 = 0.0;
  EXPECT_STATUS(adrc_adrc1f_init(&c1, &d, SCN_H, &nf), ADRC_STATUS_INVALID_B0);
  d = design_a(1);
  EXPECT_STATUS(adrc_adrc1f_init(&c1, &d, 1.0, &nf), ADRC_STATUS_SAMPLE_PERIOD_TOO_LARGE);
  EXPECT_STATUS(adrc_adrc1f_init(&c1, &d, -1.0, &nf), ADRC_STATUS_INVALID_SAMPLE_PERIOD);
  lf.rate_per_s = 0.0f;
  EXPECT_STATUS(adrc_adrc1f_init(&c1, &d, SCN_H, &lf), ADRC_STATUS_INVALID_RATE_LIMIT);
  g.ki = -1.0;
  EXPECT_STATUS(adrc_pidf2f_design_gains(&sp, &g, SCN_H, &no), ADRC_STATUS_MIXED_GAIN_SIGNS);
  g = gains(2);
  g.tf_s = 0.0;
  EXPECT_STATUS(adrc_pidf2f_design_gains(&sp, &g, SCN_H, &no), ADRC_STATUS_INVALID_FILTER);
  ld.u_max = 2.0 * SCN_U_FS;
  EXPECT_STATUS(adrc_q15adrc2_design(&sq, &d2, SCN_H, &kScaling, &ld), ADRC_STATUS_LIMIT_BEYOND_FULL_SCALE);
  EXPECT_STATUS(adrc_q15adrc2_design(&sq, &d2, 1e-5, &kScaling, &nd), ADRC_STATUS_Q15_SAMPLE_RATE_TOO_HIGH);
  EXPECT_STATUS(adrc_q15pidf1_design(&sqp, &d, 1e-5, &kScaling, &nd, ADRC_ANTI_WINDUP_TRACKING),
                ADRC_STATUS_Q15_SAMPLE_RATE_TOO_HIGH);
  {
    adrc_q15_scaling bad = kScaling;
    bad.u_full_scale = 0.0;
    EXPECT_STATUS(adrc_q15pidf1_design(&sqp, &d, SCN_H, &bad, &nd, ADRC_ANTI_WINDUP_CLAMPING), ADRC_STATUS_INVALID_SCALE);
  }
  memset(&s1, 0, sizeof s1);
  EXPECT_STATUS(adrc_adrc1f_init_from_set(&c1, &s1), ADRC_STATUS_NOT_A_SET);
  /* A set is plain bytes: a copy works like the original. */
  {
    adrc_adrc1f_set copy;
    EXPECT_STATUS(adrc_adrc1f_design(&s1, &d, SCN_H, &nf), ADRC_STATUS_OK);
    memcpy(&copy, &s1, sizeof copy);
    EXPECT_STATUS(adrc_adrc1f_init_from_set(&c1, &copy), ADRC_STATUS_OK);
  }
  /* The strings are adrc::to_string's, and every code has one. */
  {
    int code;
    for (code = ADRC_STATUS_OK; code <= ADRC_STATUS_INVALID_TRACKING_TIME; ++code) {
      const char* c_text = adrc_status_string((adrc_status)code);
      if (strcmp(c_text, c_api_ref_status_string(code)) != 0 || strcmp(c_text, "unknown status") == 0) {
        start(&line, "FAIL status string ", c_text, "");
        print(line.s);
        ++failures;
      }
    }
    if (strcmp(adrc_status_string(ADRC_STATUS_NOT_A_SET), "unknown status") == 0) ++failures;
    if (strcmp(adrc_status_string(ADRC_STATUS_NULL_POINTER), "unknown status") == 0) ++failures;
    if (strcmp(adrc_status_string(ADRC_STATUS_SET_VERSION_MISMATCH), "unknown status") == 0) ++failures;
  }
#undef EXPECT_STATUS
  start(&line, failures ? "FAIL " : "ok   ", "refused configurations and status strings", "");
  print(line.s);
  return failures;
}

int c_api_run(void (*print)(const char* line), uint32_t* hash) {
  int failures = 0, kind, src;
  *hash = 2166136261u;
  for (kind = 0; kind < C_API_KINDS; ++kind) {
    for (src = SRC_SET; src <= SRC_GAINS_INIT; ++src) {
      if (src >= SRC_GAINS_SET && !C_API_IS_PIDF(kind)) continue;
      failures += run_case(kind, src, print, hash);
    }
  }
  failures += refusals(print);
  return failures;
}
