"""Reads a blastsph particle snapshot (.vtu) with VTK's own XML reader.

read_vtu(path) -> (points, arrays): points an (N, 3) numpy array, arrays a
dict of the point-data arrays by name (numpy copies). A .pvtu (the pieces of
an MPI run, docs/parallel.md) is read as one data set, the pieces in rank
order."""
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read_vtu(path):
    r = vtk.vtkXMLPUnstructuredGridReader() if str(path).endswith(".pvtu") else vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    pd = g.GetPointData()
    arrays = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)).copy() for k in range(pd.GetNumberOfArrays())}
    return vtk_to_numpy(g.GetPoints().GetData()).copy(), arrays
