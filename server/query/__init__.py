"""Queries: which cached frames a request needs, the head calls it makes, and how dense outputs
become the answer (point maps, motion, tracks, cameras)."""
