# Shared set-up of the gaitlab workflow: validated configs and source lists.
from snakemake.utils import validate

from gaitlab.workflow import gaitlab_sources, load_model_configs, notebook_outputs

load_model_configs(config, validate)
