// SPDX-License-Identifier: BSD-3-Clause
// Deliberately allocates: the symbol check must fail on this image (its test
// expects the failure), which shows the check can catch a heap.
#include <cstdlib>

volatile int g_size = 16;

int main() {
  void* p = std::malloc(static_cast<size_t>(g_size));
  int* q = new int(3);
  const int r = (p != nullptr) + *q;
  delete q;
  std::free(p);
  return r - 2;
}
