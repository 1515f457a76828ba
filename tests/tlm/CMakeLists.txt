# tests/tlm: filled in by its component
