# The file's $ROAD_CRG_MODS block names a modifier halfcar does not know: refused, not ignored.
road: { kind: crg, file: unknown-modifier.crg }
