# Built-in towns: filled in by the routes implementation.
