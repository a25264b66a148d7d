"""The check list of the Python tests: one 'ok'/'FAIL' line per check, so a
CTest log shows every assertion, and an exit status from the failures."""


class Checklist:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        print(("ok   " if cond else "FAIL ") + what)
        if not cond:
            self.failures.append(what)

    def exit_status(self):
        print("{} failure(s)".format(len(self.failures)))
        return 1 if self.failures else 0
