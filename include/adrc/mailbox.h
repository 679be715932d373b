/* adrc/mailbox.h: tear-free updates from C (C99). A mailbox carries a
 * coefficient set, limits and a manual/automatic request from main to a
 * controller that an interrupt steps; the interrupt calls <type>_take() at
 * the start of its tick, before <type>_step(), and the tick runs either
 * entirely with the old configuration or entirely with the new one, never
 * with part of an update. The C face of adrc::Mailbox (adrc/published.hpp,
 * docs/c-api.md, "Updates from main while an interrupt steps").
 *
 * For every controller type X of adrc.h (adrc_adrc1f ... adrc_q15pidf2x),
 * the type X_mailbox and:
 *
 *   void        X_mailbox_init(X_mailbox* mailbox);              start-up, before the tick runs
 *   adrc_status X_publish_set(X_mailbox* mailbox, const X_set* set);          main
 *   adrc_status X_publish_set_and_limits(X_mailbox* mailbox, const X_set* set,
 *                                        const <limits>* limits);             main: one publication
 *   adrc_status X_publish_limits(X_mailbox* mailbox, const <limits>* limits); main
 *   void        X_publish_manual(X_mailbox* mailbox, <value> u_manual);       main
 *   void        X_publish_automatic(X_mailbox* mailbox);                      main
 *   bool        X_publication_pending(const X_mailbox* mailbox);              any context
 *   bool        X_take(X* ctrl, X_mailbox* mailbox);                          the tick, before X_step
 *   adrc_status X_take_status(const X_mailbox* mailbox);                      any context
 *
 * with <limits> adrc_limits_f (float) or adrc_q15_limits (Q15) and <value>
 * float or int16_t. A publish function refuses, with its status and
 * publishing nothing, a set that is not a set (ADRC_STATUS_NOT_A_SET) or a
 * failed design's set (its status), and limits that set_limits() would
 * refuse; a publication made while the previous one is still pending is
 * merged into it (the later set or limits replace the earlier ones), never
 * refused. X_take installs a pending publication whole (set, then limits,
 * then the mode request) and returns true; with nothing pending it is one
 * load and a branch. A refusal by the controller at the take (a standard
 * Q15 controller given a set that needs the extended precision) leaves its
 * configuration as it was and is reported by X_take_status().
 *
 * Single core, one publisher: main publishes, one interrupt takes and
 * steps. Not for a controller stepped on another core.
 */
#ifndef ADRC_MAILBOX_H
#define ADRC_MAILBOX_H

#include "adrc/adrc.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Bytes of every mailbox type (at least adrc::Mailbox's size on each core; checked in src/adrc_c.cpp). */
#define ADRC_MAILBOX_SIZE 128 /* NOLINT(cppcoreguidelines-macro-usage): C has no constexpr */

ADRC_STORAGE_(adrc_adrc1f_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_adrc2f_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_pidf1f_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_pidf2f_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15adrc1_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15adrc2_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15pidf1_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15pidf2_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15adrc1x_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15adrc2x_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15pidf1x_mailbox, ADRC_MAILBOX_SIZE, uint64_t);
ADRC_STORAGE_(adrc_q15pidf2x_mailbox, ADRC_MAILBOX_SIZE, uint64_t);

/* The functions of the list above, for type X.
 * NOLINTBEGIN(cppcoreguidelines-macro-usage, bugprone-macro-parentheses) */
#define ADRC_MAILBOX_FUNCTIONS_(X, Value, Limits)                                                \
  void X##_mailbox_init(X##_mailbox* mailbox);                                                    \
  ADRC_NODISCARD adrc_status X##_publish_set(X##_mailbox* mailbox, const X##_set* set);                          \
  ADRC_NODISCARD adrc_status X##_publish_set_and_limits(X##_mailbox* mailbox, const X##_set* set, const Limits* limits); \
  ADRC_NODISCARD adrc_status X##_publish_limits(X##_mailbox* mailbox, const Limits* limits);                     \
  void X##_publish_manual(X##_mailbox* mailbox, Value u_manual);                                  \
  void X##_publish_automatic(X##_mailbox* mailbox);                                               \
  bool X##_publication_pending(const X##_mailbox* mailbox);                                       \
  bool X##_take(X* ctrl, X##_mailbox* mailbox);                                                   \
  ADRC_NODISCARD adrc_status X##_take_status(const X##_mailbox* mailbox)

ADRC_MAILBOX_FUNCTIONS_(adrc_adrc1f, float, adrc_limits_f);
ADRC_MAILBOX_FUNCTIONS_(adrc_adrc2f, float, adrc_limits_f);
ADRC_MAILBOX_FUNCTIONS_(adrc_pidf1f, float, adrc_limits_f);
ADRC_MAILBOX_FUNCTIONS_(adrc_pidf2f, float, adrc_limits_f);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15adrc1, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15adrc2, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15pidf1, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15pidf2, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15adrc1x, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15adrc2x, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15pidf1x, int16_t, adrc_q15_limits);
ADRC_MAILBOX_FUNCTIONS_(adrc_q15pidf2x, int16_t, adrc_q15_limits);
/* NOLINTEND(cppcoreguidelines-macro-usage, bugprone-macro-parentheses) */

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* ADRC_MAILBOX_H */
