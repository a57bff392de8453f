"""fbcli: teach a robot arm with imprecise spoken-style feedback (English and Spanish)."""

__version__ = "0.1.0"
