"""Appendix A's exhibits: the ANOVA tables and the boxplots."""
