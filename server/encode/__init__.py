"""Encoding: job state, the job queue (in-process or Redis Streams) and the encode worker."""
