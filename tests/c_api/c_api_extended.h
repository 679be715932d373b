/* tests/c_api/c_api_extended.h: the closed loop the extended-precision C
 * API test runs (c_api_extended.c, C99) on adrc_q15adrc1x, adrc_q15adrc2x,
 * adrc_q15pidf1x and adrc_q15pidf2x, and the same controllers through the
 * C++ API (c_api_extended_reference.cpp: adrc::Q15Adrc<N, kExtended>,
 * adrc::Q15Pidf<N, kExtended>), which the test steps in lockstep and
 * compares bit for bit. Both sides build their designs from the numbers
 * below, each with its own API. */
#ifndef ADRC_TESTS_C_API_EXTENDED_H
#define ADRC_TESTS_C_API_EXTENDED_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum cx_kind { CX_ADRC1X, CX_ADRC2X, CX_PIDF1X, CX_PIDF2X, CX_KINDS };
#define CX_IS_PIDF(kind) ((kind) >= CX_PIDF1X)
#define CX_ORDER(kind) (((kind) & 1) + 1)

/* Designs A (start) and B (apply() at CX_TICK_APPLY), one per kind, each from
 * an ADRC design (the PIDFs through design_q15_pidf's PIDF equivalent, with
 * tracking anti-windup). Order 2 needs the extended precision: the ADRC at
 * h = 0.1 ms with Tset 5 s (x2's increments far below one unit of the word),
 * the PIDF with Tset 0.5 s at h = 1 ms (its derivative kick beyond the word);
 * order 1 is a standard set, which the extended types take as well. */
#define CX_H(kind) ((kind) == CX_ADRC2X ? 1e-4 : 1e-3)
#define CX_TSETTLE_A(kind) ((kind) == CX_ADRC1X ? 1.0 : (kind) == CX_ADRC2X ? 5.0 : (kind) == CX_PIDF1X ? 0.5 : 0.5)
#define CX_TSETTLE_B(kind) ((kind) == CX_ADRC1X ? 0.8 : (kind) == CX_ADRC2X ? 4.0 : (kind) == CX_PIDF1X ? 0.4 : 0.6)
#define CX_G 10.0
#define CX_B0 1.0
/* Full scales: Y 2, U 4; A's limits |u| <= 3, B's |u| <= 2.5 and |du/dt| <= 40/s;
 * set_limits at CX_TICK_LIMITS: |u| <= 2 (the slow order-2 ADRC: 1, which its
 * command reaches) and |du/dt| <= 20/s (a rate limit event). */
#define CX_Y_FS 2.0
#define CX_U_FS 4.0
#define CX_UMAX_A 3.0
#define CX_UMAX_B 2.5
#define CX_RATE_B 40.0
#define CX_UMAX_L(kind) ((kind) == CX_ADRC2X ? 1.0 : 2.0)
#define CX_RATE_L 20.0
/* The order-1 PIDF of raw gains whose proportional gain the standard word
 * cannot hold (kp Y/U = 1500): an extended set of order 1 (design only). */
#define CX_BIG_KP 3000.0
#define CX_BIG_KI 3000.0
#define CX_BIG_TF 0.01

/* The loop's events (tick numbers) and its length. */
#define CX_TICKS 4000
#define CX_TICK_LIMITS 500
#define CX_TICK_MANUAL 900
#define CX_TICK_AUTOMATIC 1100
#define CX_TICK_FF_START 1300
#define CX_TICK_FF_END 1800
#define CX_TICK_APPLY 1500
#define CX_TICK_APPLIED 2000
#define CX_TICK_CLEAR 2201
#define CX_TICK_REFERENCE 2500 /* r steps from 0.5 Y to -0.25 Y */

enum cx_event {
  CX_EV_LIMITS,    /* set_limits(design_q15_limits(|u| <= CX_UMAX_L, CX_RATE_L)) */
  CX_EV_MANUAL,    /* set_manual(arg) */
  CX_EV_AUTOMATIC, /* set_automatic() */
  CX_EV_APPLY,     /* apply(design B with B's limits) */
  CX_EV_APPLIED,   /* set_applied_command(arg) */
  CX_EV_CLEAR      /* clear_saturation() */
};

/* Configures the C++ controller of `kind` from design A; returns its status. */
int cx_ref_init(int kind);
/* One tick of it (raw Q15 in and out); with_ff: with u_ff. */
int cx_ref_step(int kind, int r, int y, int with_ff, int u_ff);
/* An event; returns the status where the call has one (else 0). */
int cx_ref_event(int kind, int event, int arg);
/* bit 0: saturated(), bit 1: manual mode. */
int cx_ref_flags(int kind);
int cx_ref_applied_command(int kind);
/* The limits in force (Q15 raw) and the rate limit's step (LSB per tick, 0: none). */
int cx_ref_u_min(int kind);
int cx_ref_u_max(int kind);
int cx_ref_max_step(int kind);
/* 1 when design A of `kind` (or, with big_kp, the order-1 PIDF of CX_BIG_KP)
 * is of the extended precision, as the C++ design says. */
int cx_ref_needs_extended(int kind, int big_kp);

#ifdef __cplusplus
}
#endif

#endif
