// Temporary: keeps focal_io non-empty until the readers land.
