# packaging: install rules and CPack (see issue 8)
