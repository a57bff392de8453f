"""Offline speech input (the optional `voice` extra)."""
