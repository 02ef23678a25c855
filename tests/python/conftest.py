# pytest setup for the Python module's tests (docs/testing.md): Hypothesis derandomized (the
# same cases every run), with no example database (nothing is written beside the tests) and no
# deadline (an exact decision may take longer than Hypothesis's default 200 ms on a slow runner).
from hypothesis import settings

settings.register_profile("regrasp", derandomize=True, database=None, deadline=None, max_examples=40)
settings.load_profile("regrasp")
