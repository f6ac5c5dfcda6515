"""The exception for bad input: what makes ``ergopop`` exit 2 (docs/cli.md, "Exit codes")."""

import re

# The program's messages start "file:line:col: " (or "file:line: ") when they point into a file
# (studies/input/yaml_document_rules.hpp); the file name may itself hold colons ("built-in:drilling").
_LOCATION = re.compile(r"^(.+?):(\d+)(?::(\d+))?: ")


class StudyError(ValueError):
    """A study, posture or motion file, a study name or an argument that ergopop refuses.

    ``str(error)`` is the program's message unchanged; ``file``, ``line`` and ``column`` (1-based) are
    read from its start when it points into a file, else None.
    """

    def __init__(self, message):
        super().__init__(message)
        self.message = message
        found = _LOCATION.match(message)
        self.file = found.group(1) if found else None
        self.line = int(found.group(2)) if found else None
        self.column = int(found.group(3)) if found and found.group(3) else None
