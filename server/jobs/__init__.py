"""The job lifecycle: records and their stores, the queue, generations, a worker's lease on a run
(:mod:`~fourrc.server.jobs.run`) and the submission of an upload."""
