/* tests/c_api/c_api_mailbox.c: the C mailboxes (adrc/mailbox.h), C99.
 * For a float and a Q15 controller: a controller updated through its
 * mailbox (publish in "main", take at the start of the tick) against one
 * updated by direct calls between the same two ticks, bit for bit every
 * tick, through a set with limits, limits alone, manual mode and back;
 * and the refusals (a zeroed set, a failed design's set, crossed limits)
 * publish nothing. Exits 0 when every check passed. */
#include <stdio.h>
#include <string.h>

#include "adrc/mailbox.h"

static int g_failures = 0;
#define CHECK(cond)                                               \
  do {                                                            \
    if (!(cond)) {                                                \
      ++g_failures;                                               \
      fprintf(stderr, "%s:%d: FAIL %s\n", __FILE__, __LINE__, #cond); \
    }                                                             \
  } while (0)

static void float_case(void) {
  adrc_adrc1f via_mailbox, direct;
  adrc_adrc1f_mailbox mailbox;
  adrc_adrc1f_set slow, fast, zeroed, failed;
  adrc_design design = {1, 1.0, 10.0, 1.0};
  adrc_limits_f limits = adrc_limits_f_none();
  adrc_limits_f narrow = adrc_limits_f_none();
  adrc_limits_f crossed = adrc_limits_f_none();
  float y = 0.0f;
  int k;
  limits.u_min = -2.0f;
  limits.u_max = 2.0f;
  narrow.u_min = -0.6f;
  narrow.u_max = 0.6f;
  crossed.u_min = 1.0f;
  crossed.u_max = -1.0f;
  CHECK(adrc_adrc1f_design(&slow, &design, 1e-3, &limits) == ADRC_STATUS_OK);
  design.settling_time_s = 0.4;
  CHECK(adrc_adrc1f_design(&fast, &design, 1e-3, &limits) == ADRC_STATUS_OK);
  design.b0 = 0.0;
  memset(&failed, 0, sizeof failed);
  CHECK(adrc_adrc1f_design(&failed, &design, 1e-3, &limits) == ADRC_STATUS_INVALID_B0);
  memset(&zeroed, 0, sizeof zeroed);
  CHECK(adrc_adrc1f_init_from_set(&via_mailbox, &slow) == ADRC_STATUS_OK);
  CHECK(adrc_adrc1f_init_from_set(&direct, &slow) == ADRC_STATUS_OK);
  adrc_adrc1f_mailbox_init(&mailbox);
  CHECK(!adrc_adrc1f_publication_pending(&mailbox));
  CHECK(adrc_adrc1f_publish_set(&mailbox, &zeroed) == ADRC_STATUS_NOT_A_SET);
  /* A refused design writes nothing: its set stays zeroed, not a set. */
  CHECK(adrc_adrc1f_publish_set(&mailbox, &failed) == ADRC_STATUS_NOT_A_SET);
  CHECK(adrc_adrc1f_publish_set(&mailbox, NULL) == ADRC_STATUS_NULL_POINTER);
  CHECK(adrc_adrc1f_publish_set(NULL, &slow) == ADRC_STATUS_NULL_POINTER);
  CHECK(adrc_adrc1f_publish_limits(&mailbox, NULL) == ADRC_STATUS_NULL_POINTER);
  CHECK(adrc_adrc1f_publish_set_and_limits(&mailbox, &slow, NULL) == ADRC_STATUS_NULL_POINTER);
  CHECK(adrc_adrc1f_set_measurement_range(NULL, -1.0f, 1.0f) == ADRC_STATUS_NULL_POINTER);
  CHECK(adrc_adrc1f_publish_limits(&mailbox, &crossed) == ADRC_STATUS_INVALID_LIMITS);
  CHECK(adrc_adrc1f_publish_set_and_limits(&mailbox, &fast, &crossed) == ADRC_STATUS_INVALID_LIMITS);
  CHECK(!adrc_adrc1f_publication_pending(&mailbox));
  for (k = 0; k < 400; ++k) {
    float u_a, u_b;
    const bool pending = adrc_adrc1f_publication_pending(&mailbox);
    CHECK(adrc_adrc1f_take(&via_mailbox, &mailbox) == pending); /* the tick's start */
    u_a = adrc_adrc1f_step(&via_mailbox, 1.0f, y);
    u_b = adrc_adrc1f_step(&direct, 1.0f, y);
    CHECK(memcmp(&u_a, &u_b, sizeof u_a) == 0);
    CHECK(adrc_adrc1f_is_manual(&via_mailbox) == adrc_adrc1f_is_manual(&direct));
    y += 1e-3f * (u_a - 0.2f * y); /* a plant y' = u - 0.2 y */
    /* "main", between two ticks: */
    if (k == 50) {
      CHECK(adrc_adrc1f_publish_set_and_limits(&mailbox, &fast, &narrow) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_publication_pending(&mailbox));
      CHECK(adrc_adrc1f_apply(&direct, &fast) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_set_limits(&direct, &narrow) == ADRC_STATUS_OK);
    } else if (k == 100) {
      CHECK(adrc_adrc1f_publish_limits(&mailbox, &limits) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_set_limits(&direct, &limits) == ADRC_STATUS_OK);
    } else if (k == 150) {
      adrc_adrc1f_publish_manual(&mailbox, 0.25f);
      adrc_adrc1f_set_manual(&direct, 0.25f);
    } else if (k == 200) {
      adrc_adrc1f_publish_automatic(&mailbox);
      adrc_adrc1f_set_automatic(&direct);
    } else if (k == 250) { /* two publications before one tick: both taken, in order */
      CHECK(adrc_adrc1f_publish_set(&mailbox, &slow) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_publish_limits(&mailbox, &narrow) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_apply(&direct, &slow) == ADRC_STATUS_OK);
      CHECK(adrc_adrc1f_set_limits(&direct, &narrow) == ADRC_STATUS_OK);
    }
  }
  CHECK(adrc_adrc1f_take_status(&mailbox) == ADRC_STATUS_OK);
  CHECK(!adrc_adrc1f_publication_pending(&mailbox));
}

static void q15_case(void) {
  adrc_q15adrc2 via_mailbox, direct;
  adrc_q15adrc2_mailbox mailbox;
  adrc_q15adrc2_set slow, fast, fast_ext;
  adrc_q15_limits narrow, zeroed;
  adrc_design design = {2, 4.0, 10.0, 1.0};
  const adrc_q15_scaling scaling = {4.0, 8.0};
  adrc_limits_d limits = adrc_limits_d_none();
  const adrc_limits_d none = adrc_limits_d_none();
  int16_t y = 0;
  int k;
  limits.u_min = -1.0;
  limits.u_max = 1.0;
  CHECK(adrc_q15adrc2_design(&slow, &design, 1e-3, &scaling, &none) == ADRC_STATUS_OK);
  design.settling_time_s = 2.0;
  CHECK(adrc_q15adrc2_design(&fast, &design, 1e-3, &scaling, &none) == ADRC_STATUS_OK);
  CHECK(adrc_q15adrc2_design(&fast_ext, &design, 1e-4, &scaling, &none) == ADRC_STATUS_OK);
  CHECK(adrc_q15_limits_design(&narrow, &limits, &scaling, 1e-3) == ADRC_STATUS_OK);
  memset(&zeroed, 0, sizeof zeroed);
  CHECK(adrc_q15adrc2_init_from_set(&via_mailbox, &slow) == ADRC_STATUS_OK);
  CHECK(adrc_q15adrc2_init_from_set(&direct, &slow) == ADRC_STATUS_OK);
  adrc_q15adrc2_mailbox_init(&mailbox);
  CHECK(adrc_q15adrc2_publish_limits(&mailbox, &zeroed) == ADRC_STATUS_NOT_A_SET);
  CHECK(!adrc_q15adrc2_publication_pending(&mailbox));
  for (k = 0; k < 400; ++k) {
    int16_t u_a, u_b;
    const bool pending = adrc_q15adrc2_publication_pending(&mailbox);
    CHECK(adrc_q15adrc2_take(&via_mailbox, &mailbox) == pending);
    u_a = adrc_q15adrc2_step(&via_mailbox, 8192, y);
    u_b = adrc_q15adrc2_step(&direct, 8192, y);
    CHECK(u_a == u_b);
    y = (int16_t)(y + (u_a - y / 8) / 64);
    if (k == 50) {
      CHECK(adrc_q15adrc2_publish_set_and_limits(&mailbox, &fast, &narrow) == ADRC_STATUS_OK);
      CHECK(adrc_q15adrc2_apply(&direct, &fast) == ADRC_STATUS_OK);
      CHECK(adrc_q15adrc2_set_limits(&direct, &narrow) == ADRC_STATUS_OK);
    } else if (k == 150) {
      adrc_q15adrc2_publish_manual(&mailbox, 1000);
      adrc_q15adrc2_set_manual(&direct, 1000);
    } else if (k == 200) {
      adrc_q15adrc2_publish_automatic(&mailbox);
      adrc_q15adrc2_set_automatic(&direct);
    } else if (k == 300 && adrc_q15adrc2_set_extended(&fast_ext)) {
      /* a set the standard controller refuses: reported at the take, nothing changes */
      CHECK(adrc_q15adrc2_publish_set(&mailbox, &fast_ext) == ADRC_STATUS_OK);
      CHECK(adrc_q15adrc2_apply(&direct, &fast_ext) == ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
    }
  }
  CHECK(!adrc_q15adrc2_publication_pending(&mailbox));
  CHECK(!adrc_q15adrc2_set_extended(&fast_ext) ||
        adrc_q15adrc2_take_status(&mailbox) == ADRC_STATUS_Q15_NEEDS_EXTENDED_PRECISION);
}

int main(void) {
  float_case();
  q15_case();
  printf("c_api_mailbox: %s (%d failed)\n", g_failures == 0 ? "PASS" : "FAIL", g_failures);
  return g_failures == 0 ? 0 : 1;
}
