"""fourrc.client"""
