"""gymnasium.error's classes that cfq raises: as in Gymnasium, Exceptions that are not RuntimeErrors."""


class Error(Exception):
    pass


class ResetNeeded(Error):
    pass


class ClosedEnvironmentError(Error):
    pass
