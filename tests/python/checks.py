"""The checks of the Python tests: each failed check is recorded and the test goes on, so
that one run lists every failure; the test's exit status says whether any failed."""


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        if not cond:
            self.failures.append(what)
            print("FAILED:", what)

    def exit_status(self, passed_message):
        """1 after any failure, else 0 with passed_message printed."""
        if self.failures:
            print("{} checks failed".format(len(self.failures)))
            return 1
        print(passed_message)
        return 0
