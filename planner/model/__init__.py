"""Layer 1, the model: what the files say and the values passed between layers (pydantic file
models, frozen dataclasses of numpy arrays). No physics.
"""
