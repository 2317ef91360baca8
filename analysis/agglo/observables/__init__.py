"""Analysis of agglomerate runs: dimensionless numbers, fits, observables, figures.

Engine-independent: functions take numpy arrays or pandas DataFrames and
return DataFrames (or floats), whatever program made the data.
"""
