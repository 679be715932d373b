# ESP-IDF component adrc: the directory packaging/esp-idf/adrc of a checkout, as
# an extra component directory or a local (path) dependency (docs/packaging.md).
version: "0.2.0"
description: "Linear ADRC and its PID equivalents for microcontrollers: header-only C++17 core (float, double, Q15) and a C99 API"
license: "MIT"
dependencies:
  idf: ">=5.0"
