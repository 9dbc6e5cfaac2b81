"""Co-simulated systems of GantryCrane.fmu with other FMUs (`drive`: with CraneDriveController.fmu)."""
