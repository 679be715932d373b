# Host reference models and tools (filled in by the sim work).
