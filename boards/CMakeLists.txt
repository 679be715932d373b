# Board support packages.
