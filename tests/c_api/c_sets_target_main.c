/* tests/c_api/c_sets_target_main.c: the sets made at build time by
 * `adrc tune --emit c` (build_time_sets/design_<i>.cpp, compiled here by the
 * target's C++ compiler) against the sets the C API designs on the target at
 * run time, as a C firmware under QEMU (Cortex-M4F and Cortex-M0+): the same
 * init_from_set() statuses and bit-identical closed-loop commands
 * (build_time_sets/c_sets_check.c). The exit status is the result. */
#include <stdint.h>

unsigned adrc_c_sets_check(unsigned* sets_checked, unsigned* first_failed_line);

/* Semihosting text out (c_api_target_io.cpp). */
void c_api_target_write(const char* text);
void c_api_target_write_hex(uint32_t value);

int main(void) {
  unsigned checked = 0, line = 0;
  const unsigned failures = adrc_c_sets_check(&checked, &line);
  c_api_target_write(failures == 0 && checked > 0 ? "c_sets: 0 failures, sets checked " : "c_sets: FAILED at line ");
  c_api_target_write_hex(failures == 0 ? (uint32_t)checked : (uint32_t)line);
  c_api_target_write("\n");
  return failures == 0 && checked > 0 ? 0 : 1;
}
