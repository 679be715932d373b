/* tests/c_api/c_api_host_main.c: the C API test on the host (c_api_scenario.c). */
#include <stdio.h>

#include "c_api_reference.h"

static void print_line(const char* line) { puts(line); }

int main(void) {
  uint32_t hash = 0;
  const int failures = c_api_run(print_line, &hash);
  printf("c_api: %d failures, hash 0x%08lx\n", failures, (unsigned long)hash);
  return failures == 0 ? 0 : 1;
}
