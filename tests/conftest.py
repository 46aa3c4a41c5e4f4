"""Test-suite settings shared by every test package.

The property tests (Hypothesis) run a fixed, derandomized set of examples by default, so a CI run
and a developer's run see the same inputs and a failure reproduces. Set
``SOUS_HYPOTHESIS_PROFILE=explore`` to search new random inputs with ten times as many examples (3000);
add what it finds as an ``@example`` to the test.
"""

from __future__ import annotations

import os

from hypothesis import settings

settings.register_profile("default", derandomize=True, max_examples=300)
settings.register_profile("explore", derandomize=False, max_examples=3000)
settings.load_profile(os.environ.get("SOUS_HYPOTHESIS_PROFILE", "default"))
