"""The bottom of the package: what every layer may import and nothing here imports from above — the CPU pin
and thread shares, where the project's files are, the run folder's file names, the config schemas, domains,
composition and identity (hash, method, resume checks), and the recorded runtime environment."""
