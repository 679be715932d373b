// Not a test image: it calls malloc, so that a test can show that the
// post-build heap check (boards/common/check_no_heap.cmake) rejects it.
#include <cstdlib>

#include "board.hpp"

int main() {
  adrc::board::init();
  void* volatile block = std::malloc(16);
  std::free(block);
  return 0;
}
