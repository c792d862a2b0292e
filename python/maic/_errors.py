"""The exceptions of the maic package. The compiled core raises them (python/src/errors.cpp)."""


class Error(Exception):
    """An error of maic's core that does not point at a place in an input file: a results file
    that is missing or damaged, an output folder that cannot be written, a plugin that cannot
    be loaded."""


class InputError(Error):
    """Bad user input (a workflow, a parameter, a data file), at a place in a file.

    Attributes: ``file``, ``line`` and ``column`` (1-based; 0 when unknown), ``message`` (without
    the place), and ``errors``: every error found, each an InputError, this one first (a
    workflow's validation reports them all, compiler-style). ``str()`` gives them as ``maic
    validate`` prints them: ``FILE:LINE:COL: error: MESSAGE``.
    """

    def __init__(self, message, file="", line=0, column=0, text=None):
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.text = text if text is not None else _formatted(message, file, line, column)
        self.errors = [self]
        super().__init__(self.text)

    def __str__(self):
        if len(self.errors) == 1:
            return self.text
        return "\n".join(e.text for e in self.errors) + f"\n{len(self.errors)} error(s)"

    def __reduce__(self):  # pickles with its place, as multiprocessing needs
        return (type(self), (self.message, self.file, self.line, self.column, self.text))


class RunError(Error):
    """A run in which a node failed (``maic run``'s exit status 1). The rest was saved:
    ``results`` is the path of its results.h5 (read it with maic.Results), ``summary`` what
    failed and what was skipped."""

    def __init__(self, summary, results="", exit_code=1):
        self.summary = summary
        self.results = results
        self.exit_code = exit_code
        super().__init__(summary + (f" (results: {results})" if results else ""))


class ResultsNotFound(Error, FileNotFoundError):
    """maic.Results was given a folder or file where there is no results.h5."""


def _formatted(message, file, line, column):
    """``file:line:col: error: message``, as much of the place as is known (core's Location)."""
    if not file:
        return f"error: {message}"
    where = file
    if line > 0:
        where += f":{line}"
        if column > 0:
            where += f":{column}"
    return f"{where}: error: {message}"
