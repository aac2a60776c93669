"""Layer 2: the Orekit truth model (JVM and data, forces, atmosphere, propagation, sampling, the
Java helpers in jvm/).
"""
