"""Pictures of hullsim results: matplotlib figures and rerun recordings.

Imported only by the command line, lazily; the physics never imports it.
"""
