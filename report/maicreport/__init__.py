"""The maic report program: results.h5 to PNG plots and an HTML page (see maic_report.py)."""
