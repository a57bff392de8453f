"""The paper's maths: fuzzy numbers, beta distributions, sampling and adaptation (pure; numpy + math)."""
from fbcli.params.beta import Beta
from fbcli.params.convert import convert
from fbcli.params.feedback import Update, accuracy_feedback, approve, position_feedback
from fbcli.params.fuzzy import FuzzyLR, Trapezoidal, Triangular
from fbcli.params.sampling import acceptance_rate, interval, sample, sample_batch
from fbcli.params.serialise import Model, model_from_dict, new_model
from fbcli.params.shapes import Shape
from fbcli.params.spec import DEFAULT_CONSTANTS, ParamSpec

__all__ = ["ParamSpec", "Model", "model_from_dict", "new_model", "convert", "sample", "sample_batch",
           "acceptance_rate", "interval", "Update", "position_feedback", "accuracy_feedback", "approve",
           "FuzzyLR", "Triangular", "Trapezoidal", "Beta", "Shape", "DEFAULT_CONSTANTS"]
