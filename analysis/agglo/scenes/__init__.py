"""Scene drivers: the glue between the Snakemake rules, the decks and the analysis."""
