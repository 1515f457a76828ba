# tests/core: filled in by its component
