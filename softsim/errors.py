"""User-facing error types: each message names the input, its value and what was expected."""


class SoftsimError(Exception):
    """Base of every error the CLI prints as one line (exit code 2) instead of a traceback."""


class InputError(SoftsimError, ValueError):
    """Bad input: the message names the field, the value and what was expected."""
