# An external road is an FMU's (halfcar fmu): halfcar run has no road to drive.
road: {kind: external}
