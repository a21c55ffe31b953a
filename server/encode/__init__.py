"""Encoding: the model wrapper and the encode worker."""
