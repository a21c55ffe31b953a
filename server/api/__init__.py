"""HTTP layer: routers per resource, error handlers, content negotiation."""
