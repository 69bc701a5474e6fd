"""Training the project's own offline English stanza models.

`treebank` generates robot commands with gold UD trees, `conllu` reads, writes and
validates CoNLL-U, `driver` runs stanza's trainers, `evaluate` scores the pipeline.
"""
