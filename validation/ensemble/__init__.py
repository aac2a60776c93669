"""Monte-Carlo ensembles of a plan: dispersions drawn from a seed (`dispersions`), replayed as
independent member x case x satellite tasks with resume (`run`), summarised into
ensemble.parquet, ensemble.md and fan charts (`outputs`)."""
