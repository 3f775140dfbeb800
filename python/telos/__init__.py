"""telos from Python: intent inference, scenarios and trials of a shared-autonomy MICO arm.

The compiled part (telos._telos) holds the estimator bank, the scenario loader, the trial
runner, the MICO kinematics and the collision check; this package adds the pandas views of
traces and of sweep and study databases. See docs/library.md.
"""

from telos._telos import (  # noqa: F401
    ESTIMATORS,
    CollisionWorld,
    EstimatorBank,
    Goal,
    InferenceConfig,
    InputError,
    Scenario,
    __version__,
    format_double,
    forward_kinematics,
    infer,
    jacobian,
    link_frames,
    load_goals,
    load_scenario,
)
from telos.databases import read_study, read_sweep  # noqa: F401
from telos.trial import Trial, run  # noqa: F401
