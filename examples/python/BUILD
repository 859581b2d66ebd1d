exports_files(["plan_and_plot.py"])
