/* tests/c_api/c_api_target_main.c: the C API test as a C firmware (QEMU,
 * Cortex-M4F and Cortex-M0+): the scenario of c_api_scenario.c, every
 * command compared bit for bit with the C++ API in the same image. The exit
 * status is the result (the board's start-up returns main's value). */
#include <stdint.h>

#include "c_api_reference.h"

/* Semihosting text out (c_api_target_io.cpp). */
void c_api_target_write(const char* text);
void c_api_target_write_hex(uint32_t value);

static void print_line(const char* line) {
  c_api_target_write(line);
  c_api_target_write("\n");
}

int main(void) {
  uint32_t hash = 0;
  const int failures = c_api_run(print_line, &hash);
  c_api_target_write(failures == 0 ? "c_api: 0 failures, hash " : "c_api: FAILED, hash ");
  c_api_target_write_hex(hash);
  c_api_target_write("\n");
  return failures == 0 ? 0 : 1;
}
