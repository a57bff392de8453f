"""The paper's maths: fuzzy numbers, beta distributions, sampling and adaptation (pure)."""
