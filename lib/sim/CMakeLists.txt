# The truth simulator; sources are added here.
