"""Heads: DualDPT geometry head, camera decoder/encoder, motion head."""
