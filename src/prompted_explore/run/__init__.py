"""One training run, orchestrated: ``context.open_run`` decides fresh or resumed and opens the MLflow
run; ``phases.plan`` decides the phases once; each phase trains and hands on a ``PhaseResult``;
``finish`` evaluates and logs. ``builders`` makes envs, mixer and models from their config groups.
This layer sits above agents / evaluation / tracking and below ``analysis``."""
