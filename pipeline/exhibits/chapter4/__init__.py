"""Chapter 4's exhibits: the fits' tables and figures, the networks (Tables 4.4-4.5),
the recovery study and the motion logs' summaries."""
