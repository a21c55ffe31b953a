"""fourrc.train"""
