# wholebody: sources are added to pedilab_core here.
