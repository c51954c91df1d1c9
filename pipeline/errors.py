"""The exception types the pipeline raises for bad input or bad config, and for data that
lack what one exhibit needs."""


class InputError(ValueError):
    """Bad input: the message names the file, the field, the rows and what was expected."""


class NoData(InputError):
    """Valid data without what one exhibit needs (an experiment a run's data do not have):
    the exhibit is written as n/a with this reason, the rest of the run goes on."""
