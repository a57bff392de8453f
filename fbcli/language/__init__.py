"""Language: normalise text, parse it with the Lark grammar, build intents (no robot, no storage)."""
