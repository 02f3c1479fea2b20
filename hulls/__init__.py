"""The bundled hull files (shipped as package data ``hullsim.hulls``)."""
