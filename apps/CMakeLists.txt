# Thin main programs.
