deal_ii_pickup_tests()
kessel_test_environment()
