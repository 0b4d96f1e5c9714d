"""FastConfigNet: the feasibility surrogate (paper Sec. IV), trained from the lake, in MLflow.

    env = SurrogateEnv.from_objects(env_id, radio_map, nav_graph)    # per twin + BS layout
    cand = Candidate(env_id, starts, goals, rates_bps, bandwidth_hz, rho_max, noise_psd)
    samples = featurize_many({env_id: env}, [cand, ...])
    result = train_surrogate(samples, cfg.surrogate)                  # Lightning, early stopping
    run_id, uri = log_training_run(result.model, result.metrics, cfg.mlflow, surrogate_cfg=cfg.surrogate, ...)
    screener = Screener.from_registry(cfg, env)                       # models:/fastconfignet@champion

Heavy modules (torch, lightning, mlflow) are imported by the submodules, not here.
"""

from lucid_core.surrogate.features import Candidate, FeatureSample, SurrogateEnv, featurize, featurize_many

__all__ = ["Candidate", "FeatureSample", "SurrogateEnv", "featurize", "featurize_many"]
