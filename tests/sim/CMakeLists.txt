# Tests of the host reference models.
