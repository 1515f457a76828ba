# tests/cli: filled in by its component
