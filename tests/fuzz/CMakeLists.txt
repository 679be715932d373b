# libFuzzer targets (see docs/reliability.md).
