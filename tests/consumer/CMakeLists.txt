# Consumer tests.
