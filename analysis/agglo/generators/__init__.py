"""The generators of the scenes' initial states: packings of the impact agglomerate and the
erosion bed (:mod:`.packing`), bonded agglomerates (:mod:`.bpm`), CCA fractal agglomerates
(:mod:`.cca`) and the 2D raft (:mod:`.raft`). Each writes its LIGGGHTS data file through
:func:`agglo.io.write_data`."""
