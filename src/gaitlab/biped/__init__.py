"""Compass-gait biped (Anstensrud 2013): model, impact maps, gait searches, stability."""
