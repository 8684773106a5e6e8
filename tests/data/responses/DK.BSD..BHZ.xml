<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>SeisComP3</Source>
  <Sender>GFZ</Sender>
  <Module/>
  <ModuleURI/>
  <Created>2018-04-26T15:00:20.570353Z</Created>
  <Network code="DK" startDate="1980-01-01T00:00:00.000000Z" restrictedStatus="open">
    <Description>Danish National Seismic Network</Description>
    <Station code="BSD" startDate="2004-12-04T00:00:00.000000Z" restrictedStatus="open">
      <Latitude unit="DEGREES">55.1139</Latitude>
      <Longitude unit="DEGREES">14.9147</Longitude>
      <Elevation>88.0</Elevation>
      <Site>
        <Name>Station Bornholm Skovbrynet, Denmark</Name>
        <Country>Denmark</Country>
      </Site>
      <CreationDate>2004-12-04T00:00:00.000000Z</CreationDate>
      <Channel code="BHZ" startDate="2004-12-04T00:00:00.000000Z" restrictedStatus="open" locationCode="">
        <Latitude unit="DEGREES">55.1139</Latitude>
        <Longitude unit="DEGREES">14.9147</Longitude>
        <Elevation>88.0</Elevation>
        <Depth>0.0</Depth>
        <Azimuth unit="DEGREES">0.0</Azimuth>
        <Dip unit="DEGREES">-90.0</Dip>
        <SampleRate unit="SAMPLES/S">20.0</SampleRate>
        <SampleRateRatio>
          <NumberSamples>20</NumberSamples>
          <NumberSeconds>1</NumberSeconds>
        </SampleRateRatio>
        <ClockDrift unit="SECONDS/SAMPLE">0.0</ClockDrift>
        <Sensor resourceId="Sensor#20170829123231.306616.5">
          <Type>VBB</Type>
          <Description>GFZ:DK1980:STS-2/G3/g=1500</Description>
          <Manufacturer>Streckeisen</Manufacturer>
          <Model>STS-2/G3</Model>
        </Sensor>
        <DataLogger resourceId="Datalogger#20170829123231.308231.7">
          <Type>Nanometrics HDR24</Type>
          <Description>GFZ:DK1980:HDR24/N/g=788033</Description>
          <Manufacturer>Nanometrics</Manufacturer>
          <Model>HDR24</Model>
        </DataLogger>
        <Response>
          <InstrumentSensitivity>
            <Value>635942631.0</Value>
            <Frequency>0.02</Frequency>
            <InputUnits>
              <Name>M/S</Name>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros name="GFZ:DK1980:STS-2/G3/g=1500" resourceId="ResponsePAZ#20170829123231.307035.6">
              <InputUnits>
                <Name>M/S</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>3.46844e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="11">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="12">
                <Real>0.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="13">
                <Real>-15.15</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="14">
                <Real>-176.6</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Zero number="15">
                <Real>-463.1</Real>
                <Imaginary>430.5</Imaginary>
              </Zero>
              <Zero number="16">
                <Real>-463.1</Real>
                <Imaginary>-430.5</Imaginary>
              </Zero>
              <Pole number="0">
                <Real>-0.037</Real>
                <Imaginary>0.037</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-0.037</Real>
                <Imaginary>-0.037</Imaginary>
              </Pole>
              <Pole number="2">
                <Real>-15.64</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real>-97.34</Real>
                <Imaginary>-400.7</Imaginary>
              </Pole>
              <Pole number="4">
                <Real>-97.34</Real>
                <Imaginary>400.7</Imaginary>
              </Pole>
              <Pole number="5">
                <Real>-255.1</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="6">
                <Real>-374.8</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="7">
                <Real>-520.3</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
              <Pole number="8">
                <Real>-10530.0</Real>
                <Imaginary>10050.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real>-10530.0</Real>
                <Imaginary>-10050.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real>-13300.0</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>0.02</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <PolesZeros name="GFZ:DK1980:HDR24_digipaz_1" resourceId="ResponsePAZ#20170829123231.308452.8">
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>1406310000000.0</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Pole number="0">
                <Real>-9904.8</Real>
                <Imaginary>3786.0</Imaginary>
              </Pole>
              <Pole number="1">
                <Real>-9904.8</Real>
                <Imaginary>-3786.0</Imaginary>
              </Pole>
              <Pole number="2">
                <Real>-12507.3</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>0.538</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">30000.0</InputSampleRate>
              <Factor>1</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>788033.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="4">
            <FIR name="GFZ:DK1980:HDR24_FIR_1" resourceId="ResponseFIR#20170829123231.308856.9">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>3.78878e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000199727</NumeratorCoefficient>
              <NumeratorCoefficient>0.000591277</NumeratorCoefficient>
              <NumeratorCoefficient>0.00119834</NumeratorCoefficient>
              <NumeratorCoefficient>0.0016772</NumeratorCoefficient>
              <NumeratorCoefficient>0.00123444</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00115877</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00607173</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0126102</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0176669</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0161537</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00263181</NumeratorCoefficient>
              <NumeratorCoefficient>0.0260166</NumeratorCoefficient>
              <NumeratorCoefficient>0.0680539</NumeratorCoefficient>
              <NumeratorCoefficient>0.115986</NumeratorCoefficient>
              <NumeratorCoefficient>0.158234</NumeratorCoefficient>
              <NumeratorCoefficient>0.18305</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">30000.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="5">
            <FIR name="GFZ:DK1980:HDR24_FIR_2" resourceId="ResponseFIR#20170829123231.309486.10">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>6.58791e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000189997</NumeratorCoefficient>
              <NumeratorCoefficient>-4.82719e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00121678</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00245761</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000568704</NumeratorCoefficient>
              <NumeratorCoefficient>0.00649528</NumeratorCoefficient>
              <NumeratorCoefficient>0.0129497</NumeratorCoefficient>
              <NumeratorCoefficient>0.00544901</NumeratorCoefficient>
              <NumeratorCoefficient>-0.021593</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0469646</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0271107</NumeratorCoefficient>
              <NumeratorCoefficient>0.0656651</NumeratorCoefficient>
              <NumeratorCoefficient>0.202943</NumeratorCoefficient>
              <NumeratorCoefficient>0.306183</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">6000.0</InputSampleRate>
              <Factor>3</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="6">
            <FIR name="GFZ:DK1980:HDR24_FIR_3" resourceId="ResponseFIR#20170829123231.309826.11">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>-1.0469e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-2.37759e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-5.71898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>3.42359e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.05109e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-4.39314e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-7.44501e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.35697e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000136269</NumeratorCoefficient>
              <NumeratorCoefficient>1.27756e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000202509</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000112215</NumeratorCoefficient>
              <NumeratorCoefficient>0.000248813</NumeratorCoefficient>
              <NumeratorCoefficient>0.000273009</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000237879</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000488299</NumeratorCoefficient>
              <NumeratorCoefficient>0.000125725</NumeratorCoefficient>
              <NumeratorCoefficient>0.000727343</NumeratorCoefficient>
              <NumeratorCoefficient>0.000129368</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000931762</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000552402</NumeratorCoefficient>
              <NumeratorCoefficient>0.00101653</NumeratorCoefficient>
              <NumeratorCoefficient>0.00113568</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000879633</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00182378</NumeratorCoefficient>
              <NumeratorCoefficient>0.000420099</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250427</NumeratorCoefficient>
              <NumeratorCoefficient>0.000436356</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00300832</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00170771</NumeratorCoefficient>
              <NumeratorCoefficient>0.00312431</NumeratorCoefficient>
              <NumeratorCoefficient>0.00332718</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00262574</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00512246</NumeratorCoefficient>
              <NumeratorCoefficient>0.00131145</NumeratorCoefficient>
              <NumeratorCoefficient>0.00680853</NumeratorCoefficient>
              <NumeratorCoefficient>0.000946345</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00799837</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00415349</NumeratorCoefficient>
              <NumeratorCoefficient>0.00823239</NumeratorCoefficient>
              <NumeratorCoefficient>0.00815258</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00702311</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0125959</NumeratorCoefficient>
              <NumeratorCoefficient>0.003906</NumeratorCoefficient>
              <NumeratorCoefficient>0.0169353</NumeratorCoefficient>
              <NumeratorCoefficient>0.00151894</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0204222</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00957991</NumeratorCoefficient>
              <NumeratorCoefficient>0.0220943</NumeratorCoefficient>
              <NumeratorCoefficient>0.0206082</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0206774</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0352195</NumeratorCoefficient>
              <NumeratorCoefficient>0.0141705</NumeratorCoefficient>
              <NumeratorCoefficient>0.0552559</NumeratorCoefficient>
              <NumeratorCoefficient>0.00190459</NumeratorCoefficient>
              <NumeratorCoefficient>-0.087902</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0450415</NumeratorCoefficient>
              <NumeratorCoefficient>0.182297</NumeratorCoefficient>
              <NumeratorCoefficient>0.410586</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">2000.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="7">
            <FIR name="GFZ:DK1980:HDR24_FIR_4" resourceId="ResponseFIR#20170829123231.310274.12">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>1.27829e-05</NumeratorCoefficient>
              <NumeratorCoefficient>4.86436e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000114412</NumeratorCoefficient>
              <NumeratorCoefficient>0.000191012</NumeratorCoefficient>
              <NumeratorCoefficient>0.000219187</NumeratorCoefficient>
              <NumeratorCoefficient>0.000104308</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000242629</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000828811</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00149734</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00189428</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00154402</NumeratorCoefficient>
              <NumeratorCoefficient>-5.73342e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.00257422</NumeratorCoefficient>
              <NumeratorCoefficient>0.00572408</NumeratorCoefficient>
              <NumeratorCoefficient>0.00808691</NumeratorCoefficient>
              <NumeratorCoefficient>0.00798133</NumeratorCoefficient>
              <NumeratorCoefficient>0.00400912</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00410132</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0148003</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0245514</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0284513</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0216121</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000939619</NumeratorCoefficient>
              <NumeratorCoefficient>0.0333076</NumeratorCoefficient>
              <NumeratorCoefficient>0.0768324</NumeratorCoefficient>
              <NumeratorCoefficient>0.121895</NumeratorCoefficient>
              <NumeratorCoefficient>0.159156</NumeratorCoefficient>
              <NumeratorCoefficient>0.180251</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">1000.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="8">
            <FIR name="GFZ:DK1980:HDR24_FIR_5" resourceId="ResponseFIR#20170829123231.310627.13">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>-1.0469e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-2.37759e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-5.71898e-06</NumeratorCoefficient>
              <NumeratorCoefficient>3.42359e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.05109e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-4.39314e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-7.44501e-05</NumeratorCoefficient>
              <NumeratorCoefficient>3.35697e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000136269</NumeratorCoefficient>
              <NumeratorCoefficient>1.27756e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000202509</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000112215</NumeratorCoefficient>
              <NumeratorCoefficient>0.000248813</NumeratorCoefficient>
              <NumeratorCoefficient>0.000273009</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000237879</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000488299</NumeratorCoefficient>
              <NumeratorCoefficient>0.000125725</NumeratorCoefficient>
              <NumeratorCoefficient>0.000727343</NumeratorCoefficient>
              <NumeratorCoefficient>0.000129368</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000931762</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000552402</NumeratorCoefficient>
              <NumeratorCoefficient>0.00101653</NumeratorCoefficient>
              <NumeratorCoefficient>0.00113568</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000879633</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00182378</NumeratorCoefficient>
              <NumeratorCoefficient>0.000420099</NumeratorCoefficient>
              <NumeratorCoefficient>0.00250427</NumeratorCoefficient>
              <NumeratorCoefficient>0.000436356</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00300832</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00170771</NumeratorCoefficient>
              <NumeratorCoefficient>0.00312431</NumeratorCoefficient>
              <NumeratorCoefficient>0.00332718</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00262574</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00512246</NumeratorCoefficient>
              <NumeratorCoefficient>0.00131145</NumeratorCoefficient>
              <NumeratorCoefficient>0.00680853</NumeratorCoefficient>
              <NumeratorCoefficient>0.000946345</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00799837</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00415349</NumeratorCoefficient>
              <NumeratorCoefficient>0.00823239</NumeratorCoefficient>
              <NumeratorCoefficient>0.00815258</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00702311</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0125959</NumeratorCoefficient>
              <NumeratorCoefficient>0.003906</NumeratorCoefficient>
              <NumeratorCoefficient>0.0169353</NumeratorCoefficient>
              <NumeratorCoefficient>0.00151894</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0204222</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00957991</NumeratorCoefficient>
              <NumeratorCoefficient>0.0220943</NumeratorCoefficient>
              <NumeratorCoefficient>0.0206082</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0206774</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0352195</NumeratorCoefficient>
              <NumeratorCoefficient>0.0141705</NumeratorCoefficient>
              <NumeratorCoefficient>0.0552559</NumeratorCoefficient>
              <NumeratorCoefficient>0.00190459</NumeratorCoefficient>
              <NumeratorCoefficient>-0.087902</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0450415</NumeratorCoefficient>
              <NumeratorCoefficient>0.182297</NumeratorCoefficient>
              <NumeratorCoefficient>0.410586</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">200.0</InputSampleRate>
              <Factor>2</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="9">
            <PolesZeros name="GFZ:DK1980:HDR24_iirpaz_1" resourceId="ResponsePAZ#20170829123231.311077.14">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <PzTransferFunctionType>DIGITAL (Z-TRANSFORM)</PzTransferFunctionType>
              <NormalizationFactor>0.999969</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="1">
                <Real>1.0</Real>
                <Imaginary>0.0</Imaginary>
              </Zero>
              <Pole number="0">
                <Real>0.99937</Real>
                <Imaginary>0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="10">
            <FIR name="GFZ:DK1980:HDR24_FIR_6" resourceId="ResponseFIR#20170829123231.311417.15">
              <InputUnits>
                <Name>COUNTS</Name>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
              </OutputUnits>
              <Symmetry>EVEN</Symmetry>
              <NumeratorCoefficient>4.03246e-05</NumeratorCoefficient>
              <NumeratorCoefficient>7.45328e-05</NumeratorCoefficient>
              <NumeratorCoefficient>0.000123455</NumeratorCoefficient>
              <NumeratorCoefficient>0.000170189</NumeratorCoefficient>
              <NumeratorCoefficient>0.00019731</NumeratorCoefficient>
              <NumeratorCoefficient>0.000185489</NumeratorCoefficient>
              <NumeratorCoefficient>0.000119346</NumeratorCoefficient>
              <NumeratorCoefficient>-5.7231e-06</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000177923</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000367326</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00052951</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000615009</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000583235</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000417284</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000134952</NumeratorCoefficient>
              <NumeratorCoefficient>0.000208333</NumeratorCoefficient>
              <NumeratorCoefficient>0.000527709</NumeratorCoefficient>
              <NumeratorCoefficient>0.00072819</NumeratorCoefficient>
              <NumeratorCoefficient>0.000731259</NumeratorCoefficient>
              <NumeratorCoefficient>0.00050192</NumeratorCoefficient>
              <NumeratorCoefficient>6.78318e-05</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000477149</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000989158</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00130892</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00130736</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000930017</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000226254</NumeratorCoefficient>
              <NumeratorCoefficient>0.000648348</NumeratorCoefficient>
              <NumeratorCoefficient>0.00146171</NumeratorCoefficient>
              <NumeratorCoefficient>0.00196322</NumeratorCoefficient>
              <NumeratorCoefficient>0.00195662</NumeratorCoefficient>
              <NumeratorCoefficient>0.00136772</NumeratorCoefficient>
              <NumeratorCoefficient>0.000285463</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00104039</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00225068</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00296907</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00291274</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00199058</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000357354</NumeratorCoefficient>
              <NumeratorCoefficient>0.00159884</NumeratorCoefficient>
              <NumeratorCoefficient>0.00334097</NumeratorCoefficient>
              <NumeratorCoefficient>0.00432376</NumeratorCoefficient>
              <NumeratorCoefficient>0.00415564</NumeratorCoefficient>
              <NumeratorCoefficient>0.002736</NumeratorCoefficient>
              <NumeratorCoefficient>0.000323431</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00249475</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00493494</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0062252</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00583614</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00366897</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000139409</NumeratorCoefficient>
              <NumeratorCoefficient>0.00388023</NumeratorCoefficient>
              <NumeratorCoefficient>0.00726123</NumeratorCoefficient>
              <NumeratorCoefficient>0.00891936</NumeratorCoefficient>
              <NumeratorCoefficient>0.00814025</NumeratorCoefficient>
              <NumeratorCoefficient>0.00483705</NumeratorCoefficient>
              <NumeratorCoefficient>-0.000343478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00611567</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0108478</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0129927</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0115499</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00643038</NumeratorCoefficient>
              <NumeratorCoefficient>0.0013912</NumeratorCoefficient>
              <NumeratorCoefficient>0.0100057</NumeratorCoefficient>
              <NumeratorCoefficient>0.0169806</NumeratorCoefficient>
              <NumeratorCoefficient>0.0199734</NumeratorCoefficient>
              <NumeratorCoefficient>0.0174066</NumeratorCoefficient>
              <NumeratorCoefficient>0.00902946</NumeratorCoefficient>
              <NumeratorCoefficient>-0.00379497</NumeratorCoefficient>
              <NumeratorCoefficient>-0.018183</NumeratorCoefficient>
              <NumeratorCoefficient>-0.030223</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0357833</NumeratorCoefficient>
              <NumeratorCoefficient>-0.031469</NumeratorCoefficient>
              <NumeratorCoefficient>-0.0155044</NumeratorCoefficient>
              <NumeratorCoefficient>0.0116724</NumeratorCoefficient>
              <NumeratorCoefficient>0.0472683</NumeratorCoefficient>
              <NumeratorCoefficient>0.0865082</NumeratorCoefficient>
              <NumeratorCoefficient>0.123467</NumeratorCoefficient>
              <NumeratorCoefficient>0.152194</NumeratorCoefficient>
              <NumeratorCoefficient>0.167894</NumeratorCoefficient>
            </FIR>
            <Decimation>
              <InputSampleRate unit="HERTZ">100.0</InputSampleRate>
              <Factor>5</Factor>
              <Offset>0</Offset>
              <Delay>0.0</Delay>
              <Correction>0.0</Correction>
            </Decimation>
            <StageGain>
              <Value>1.0</Value>
              <Frequency>0.0</Frequency>
            </StageGain>
          </Stage>
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
