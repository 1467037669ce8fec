"""YADE helpers (docs/python.md, "YADE"); filled in below."""
