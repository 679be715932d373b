# Zephyr module: list this repository in the application's west.yml (or pass
# it in ZEPHYR_EXTRA_MODULES) and set CONFIG_ADRC=y (docs/packaging.md).
name: adrc
build:
  cmake: zephyr
  kconfig: zephyr/Kconfig
