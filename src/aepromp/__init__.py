"""aepromp: action representations of human motion with autoencoders and ProMPs.

Reproduces and extends Baierl (2020), *Learning Action Representations for
Primitives-Based Motion Generation*, TU Darmstadt.
"""

__version__ = "0.1.0"
