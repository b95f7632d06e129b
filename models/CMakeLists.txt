# Robot descriptions (MJCF) and their per-robot settings.
