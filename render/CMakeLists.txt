# Filled in by its implementation (cameras: issue 7).
