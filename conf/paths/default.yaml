root: ${hydra:runtime.cwd}
output_dir: ${hydra:runtime.output_dir}
# One proposal cache per project, shared by its runs (not per run): the gate's SAC phase asks the LLM
# exactly what llm_sac_shaping of the same seed asked, so when it runs second its window costs no calls.
# null: a cache per run, in its output folder.
proposal_cache: ${paths.root}/outputs/proposal_cache.sqlite
