# LCM message types; see lcmtypes/README.
