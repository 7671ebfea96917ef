"""SLIP hopper with an upper body (Lee & Oh, JMST 2015)."""
