"""Exhibits: the table type, the builders per chapter, rendering, and the figures."""
