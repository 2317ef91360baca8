"""agglo: DEM models and workflows for particle agglomerates (LIGGGHTS, YADE)."""

__version__ = "0.1.0"
