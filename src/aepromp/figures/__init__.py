"""The figures of the pipeline: what each figure is (its registry entry), how its rows are
selected, how it is drawn and what its caption says.

- :mod:`~aepromp.figures.spec`: what a figure is (:class:`~aepromp.figures.spec.FigureSpec`)
  and the builders of the specs that several figures share;
- :mod:`~aepromp.figures.registry`: one :class:`~aepromp.figures.spec.FigureSpec` per
  figure and the queries Snakemake asks of them (files, settings, ``rule all``);
- :mod:`~aepromp.figures.draw`: draw a figure of the registry and fill its caption;
- :mod:`~aepromp.figures.select`: the rows a figure draws, selected once;
- :mod:`~aepromp.figures.facts`: the values of the captions;
- :mod:`~aepromp.figures.data`, :mod:`~aepromp.figures.autoencoders`,
  :mod:`~aepromp.figures.prediction`, :mod:`~aepromp.figures.generation`: the draw
  functions of each section: select, plot (:mod:`aepromp.plots`), state the facts.
"""
