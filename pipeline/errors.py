"""The one exception type the pipeline raises for bad input or bad config."""


class InputError(ValueError):
    """Bad input: the message names the file, the field, the rows and what was expected."""
