"""Statistics of Chapters 5-6 and Appendix A as pure functions on arrays.

Every function takes arrays (or small mappings of arrays) and returns a small frozen
result object with a ``to_frame()`` method giving the tidy table the thesis prints.
Nothing here reads files given by the user, reads config or imports ``dnf_core`` or
``pipeline``.
"""

from analysis.anova import AnovaTable, TukeyKramer, anova1, tukey_kramer
from analysis.effect_size import EffectSize, cohens_d, cohens_dz
from analysis.normality import JarqueBeraResult, jarque_bera
from analysis.proportions import ProportionTest, difference_of_proportions

__all__ = [
    "AnovaTable",
    "EffectSize",
    "JarqueBeraResult",
    "ProportionTest",
    "TukeyKramer",
    "anova1",
    "cohens_d",
    "cohens_dz",
    "difference_of_proportions",
    "jarque_bera",
    "tukey_kramer",
]
