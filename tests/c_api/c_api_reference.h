/* tests/c_api/c_api_reference.h: the closed-loop scenario the C API test runs
 * (c_api_scenario.c, C99) and the same controllers through the C++ API
 * (c_api_reference.cpp), which the scenario steps in lockstep and compares
 * bit for bit. Both sides build their designs from the numbers below, each
 * with its own API, so that a wrong conversion in the C API shows. */
#ifndef ADRC_TESTS_C_API_REFERENCE_H
#define ADRC_TESTS_C_API_REFERENCE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum c_api_kind {
  C_API_ADRC1F, C_API_ADRC2F, C_API_PIDF1F, C_API_PIDF2F,
  C_API_Q15ADRC1, C_API_Q15ADRC2, C_API_Q15PIDF1, C_API_Q15PIDF2,
  C_API_KINDS
};
#define C_API_IS_Q15(kind) ((kind) >= C_API_Q15ADRC1)
#define C_API_IS_PIDF(kind) ((kind) == C_API_PIDF1F || (kind) == C_API_PIDF2F || \
                             (kind) == C_API_Q15PIDF1 || (kind) == C_API_Q15PIDF2)
#define C_API_ORDER(kind) (((kind) & 1) + 1)

/* The scenario: h = 1 ms; design A (start), design B (re-tune: faster). Every Q15 set
 * of it is of the standard precision (the extended types: c_api_extended.c). */
#define SCN_H 0.001
#define SCN_TSETTLE_A(order) ((order) == 1 ? 0.5 : 1.0)
#define SCN_TSETTLE_B(order) ((order) == 1 ? 0.25 : 0.6)
#define SCN_G 10.0
#define SCN_B0(order) ((order) == 1 ? 5.0 : 1.0)
/* Raw PIDF gains (the "gains" cases): a PI for order 1, a PID for order 2. */
#define SCN_KP(order) ((order) == 1 ? 0.5 : 4.0)
#define SCN_KI(order) ((order) == 1 ? 2.0 : 2.0)
#define SCN_KD(order) ((order) == 1 ? 0.0 : 3.0)
#define SCN_TF(order) ((order) == 1 ? 0.01 : 0.02)
#define SCN_D(order) ((order) == 1 ? 0.0 : 0.7)
#define SCN_BW 1.0
/* Limits: A's |u| <= 2; from the "limits" event |u| <= 1.5 and |du/dt| <= 50/s. */
#define SCN_UMAX_A 2.0
#define SCN_UMAX_B 1.5
#define SCN_RATE_B 50.0
/* Q15 full scales of y and u. */
#define SCN_Y_FS 2.0
#define SCN_U_FS 16.0

/* Events of the scenario (c_api_ref_event's `event`). */
enum c_api_event {
  C_API_EV_LIMITS,     /* float: set_limits(B's); Q15: apply(design A with B's limits) */
  C_API_EV_MANUAL,     /* set_manual(arg) (float value, or Q15 raw) */
  C_API_EV_AUTOMATIC,  /* set_automatic() */
  C_API_EV_RETUNE,     /* apply(design B with B's limits) */
  C_API_EV_APPLIED,    /* set_applied_command(arg) */
  C_API_EV_CLEAR       /* clear_fault() / clear_saturation() */
};

/* Configures the C++ controller of `kind` (from design A, or for the PIDFs
 * with from_gains from the raw gains, with A's limits); returns its status. */
int c_api_ref_init(int kind, int from_gains);
/* One tick of it; Q15 kinds take and return raw Q15 in the float's place (exactly). */
float c_api_ref_step(int kind, float r, float y, int with_ff, float u_ff);
/* An event; returns the status where the call has one (else 0). */
int c_api_ref_event(int kind, int event, float arg);
/* bit 0: fault() (float) or saturated() (Q15); bit 1: manual mode. */
int c_api_ref_flags(int kind);
/* adrc::to_string of a code. */
const char* c_api_ref_status_string(int code);

/* The scenario (c_api_scenario.c): runs every case, writes a line per case
 * and per failure through `print`, returns the number of failures and the
 * hash of every command and flag in *hash. */
int c_api_run(void (*print)(const char* line), uint32_t* hash);

#ifdef __cplusplus
}
#endif

#endif
