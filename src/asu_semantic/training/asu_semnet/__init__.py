"""Training, export and checking of ASU's semantic network (asu_semantic)."""
