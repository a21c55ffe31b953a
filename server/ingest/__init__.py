"""Ingest: the upload streamed to disk and hashed, the video probed and decoded with OpenCV,
and the content-derived video id."""
