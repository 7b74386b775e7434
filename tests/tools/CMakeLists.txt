# luxbound-ff end-to-end tests (owned by the CLI work)
