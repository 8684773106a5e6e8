<?xml version='1.0' encoding='UTF-8'?>
<FDSNStationXML xmlns="http://www.fdsn.org/xml/station/1" schemaVersion="1.2">
  <Source>ObsPy's obspy.io.xseed version 1.5.2</Source>
  <Module>ObsPy 1.5.2</Module>
  <ModuleURI>https://www.obspy.org</ModuleURI>
  <Created>2026-12-17T14:37:17.044826Z</Created>
  <Network code="CH">
    <Station code="LLS">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:17.042263Z</CreationDate>
      <Channel code="HHZ" startDate="1999-01-19T00:00:00.000000Z" endDate="2004-03-25T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <SampleRate>120.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>627615000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>3.4684e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real minusError="0.0" plusError="0.0">-15.15</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real minusError="0.0" plusError="0.0">-176.6</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real minusError="0.0" plusError="0.0">-463.1</Real>
                <Imaginary minusError="0.0" plusError="0.0">-430.5</Imaginary>
              </Zero>
              <Zero number="5">
                <Real minusError="0.0" plusError="0.0">-463.1</Real>
                <Imaginary minusError="0.0" plusError="0.0">430.5</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-0.037</Real>
                <Imaginary minusError="0.0" plusError="0.0">-0.037</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-0.037</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.037</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-15.64</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-97.34</Real>
                <Imaginary minusError="0.0" plusError="0.0">-400.7</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.0" plusError="0.0">-97.34</Real>
                <Imaginary minusError="0.0" plusError="0.0">400.7</Imaginary>
              </Pole>
              <Pole number="5">
                <Real minusError="0.0" plusError="0.0">-374.8</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="6">
                <Real minusError="0.0" plusError="0.0">-520.3</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="7">
                <Real minusError="0.0" plusError="0.0">-10530.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">-10050.0</Imaginary>
              </Pole>
              <Pole number="8">
                <Real minusError="0.0" plusError="0.0">-10530.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">10050.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real minusError="0.0" plusError="0.0">-13300.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real minusError="0.0" plusError="0.0">-255.097</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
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
              <Value>418410.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>3.78878e-05</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>3.78878e-05</Numerator>
            </Coefficients>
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
          <Stage number="4">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>3.78878e-05</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>3.78878e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">6000.0</InputSampleRate>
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
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.27829e-05</Numerator>
              <Numerator>4.86436e-05</Numerator>
              <Numerator>0.000114412</Numerator>
              <Numerator>0.000191012</Numerator>
              <Numerator>0.000219187</Numerator>
              <Numerator>0.000104308</Numerator>
              <Numerator>-0.00024263</Numerator>
              <Numerator>-0.000828811</Numerator>
              <Numerator>-0.00149734</Numerator>
              <Numerator>-0.00189428</Numerator>
              <Numerator>-0.00154402</Numerator>
              <Numerator>-5.73342e-05</Numerator>
              <Numerator>0.00257422</Numerator>
              <Numerator>0.00572408</Numerator>
              <Numerator>0.00808691</Numerator>
              <Numerator>0.00798133</Numerator>
              <Numerator>0.00400912</Numerator>
              <Numerator>-0.00410132</Numerator>
              <Numerator>-0.0148003</Numerator>
              <Numerator>-0.0245514</Numerator>
              <Numerator>-0.0284513</Numerator>
              <Numerator>-0.0216121</Numerator>
              <Numerator>-0.000939619</Numerator>
              <Numerator>0.0333076</Numerator>
              <Numerator>0.0768324</Numerator>
              <Numerator>0.121895</Numerator>
              <Numerator>0.159156</Numerator>
              <Numerator>0.180251</Numerator>
              <Numerator>0.180251</Numerator>
              <Numerator>0.159156</Numerator>
              <Numerator>0.121895</Numerator>
              <Numerator>0.0768324</Numerator>
              <Numerator>0.0333076</Numerator>
              <Numerator>-0.000939619</Numerator>
              <Numerator>-0.0216121</Numerator>
              <Numerator>-0.0284513</Numerator>
              <Numerator>-0.0245514</Numerator>
              <Numerator>-0.0148003</Numerator>
              <Numerator>-0.00410132</Numerator>
              <Numerator>0.00400912</Numerator>
              <Numerator>0.00798133</Numerator>
              <Numerator>0.00808691</Numerator>
              <Numerator>0.00572408</Numerator>
              <Numerator>0.00257422</Numerator>
              <Numerator>-5.73342e-05</Numerator>
              <Numerator>-0.00154402</Numerator>
              <Numerator>-0.00189428</Numerator>
              <Numerator>-0.00149734</Numerator>
              <Numerator>-0.000828811</Numerator>
              <Numerator>-0.00024263</Numerator>
              <Numerator>0.000104308</Numerator>
              <Numerator>0.000219187</Numerator>
              <Numerator>0.000191012</Numerator>
              <Numerator>0.000114412</Numerator>
              <Numerator>4.86436e-05</Numerator>
              <Numerator>1.27829e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">1200.0</InputSampleRate>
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
          <Stage number="6">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>-1.0469e-05</Numerator>
              <Numerator>-2.37758e-05</Numerator>
              <Numerator>-5.71898e-06</Numerator>
              <Numerator>3.42359e-05</Numerator>
              <Numerator>3.05109e-05</Numerator>
              <Numerator>-4.39314e-05</Numerator>
              <Numerator>-7.44501e-05</Numerator>
              <Numerator>3.35697e-05</Numerator>
              <Numerator>0.000136269</Numerator>
              <Numerator>1.27756e-05</Numerator>
              <Numerator>-0.000202509</Numerator>
              <Numerator>-0.000112215</Numerator>
              <Numerator>0.000248813</Numerator>
              <Numerator>0.000273009</Numerator>
              <Numerator>-0.000237879</Numerator>
              <Numerator>-0.000488299</Numerator>
              <Numerator>0.000125725</Numerator>
              <Numerator>0.000727343</Numerator>
              <Numerator>0.000129368</Numerator>
              <Numerator>-0.000931762</Numerator>
              <Numerator>-0.000552402</Numerator>
              <Numerator>0.00101653</Numerator>
              <Numerator>0.00113568</Numerator>
              <Numerator>-0.000879633</Numerator>
              <Numerator>-0.00182378</Numerator>
              <Numerator>0.000420099</Numerator>
              <Numerator>0.00250427</Numerator>
              <Numerator>0.000436356</Numerator>
              <Numerator>-0.00300832</Numerator>
              <Numerator>-0.00170771</Numerator>
              <Numerator>0.00312431</Numerator>
              <Numerator>0.00332718</Numerator>
              <Numerator>-0.00262574</Numerator>
              <Numerator>-0.00512246</Numerator>
              <Numerator>0.00131145</Numerator>
              <Numerator>0.00680853</Numerator>
              <Numerator>0.000946345</Numerator>
              <Numerator>-0.00799837</Numerator>
              <Numerator>-0.00415349</Numerator>
              <Numerator>0.00823239</Numerator>
              <Numerator>0.00815258</Numerator>
              <Numerator>-0.00702311</Numerator>
              <Numerator>-0.0125959</Numerator>
              <Numerator>0.003906</Numerator>
              <Numerator>0.0169353</Numerator>
              <Numerator>0.00151894</Numerator>
              <Numerator>-0.0204222</Numerator>
              <Numerator>-0.00957991</Numerator>
              <Numerator>0.0220943</Numerator>
              <Numerator>0.0206082</Numerator>
              <Numerator>-0.0206774</Numerator>
              <Numerator>-0.0352195</Numerator>
              <Numerator>0.0141705</Numerator>
              <Numerator>0.0552558</Numerator>
              <Numerator>0.00190459</Numerator>
              <Numerator>-0.087902</Numerator>
              <Numerator>-0.0450415</Numerator>
              <Numerator>0.182297</Numerator>
              <Numerator>0.410586</Numerator>
              <Numerator>0.410586</Numerator>
              <Numerator>0.182297</Numerator>
              <Numerator>-0.0450415</Numerator>
              <Numerator>-0.087902</Numerator>
              <Numerator>0.00190459</Numerator>
              <Numerator>0.0552558</Numerator>
              <Numerator>0.0141705</Numerator>
              <Numerator>-0.0352195</Numerator>
              <Numerator>-0.0206774</Numerator>
              <Numerator>0.0206082</Numerator>
              <Numerator>0.0220943</Numerator>
              <Numerator>-0.00957991</Numerator>
              <Numerator>-0.0204222</Numerator>
              <Numerator>0.00151894</Numerator>
              <Numerator>0.0169353</Numerator>
              <Numerator>0.003906</Numerator>
              <Numerator>-0.0125959</Numerator>
              <Numerator>-0.00702311</Numerator>
              <Numerator>0.00815258</Numerator>
              <Numerator>0.00823239</Numerator>
              <Numerator>-0.00415349</Numerator>
              <Numerator>-0.00799837</Numerator>
              <Numerator>0.000946345</Numerator>
              <Numerator>0.00680853</Numerator>
              <Numerator>0.00131145</Numerator>
              <Numerator>-0.00512246</Numerator>
              <Numerator>-0.00262574</Numerator>
              <Numerator>0.00332718</Numerator>
              <Numerator>0.00312431</Numerator>
              <Numerator>-0.00170771</Numerator>
              <Numerator>-0.00300832</Numerator>
              <Numerator>0.000436356</Numerator>
              <Numerator>0.00250427</Numerator>
              <Numerator>0.000420099</Numerator>
              <Numerator>-0.00182378</Numerator>
              <Numerator>-0.000879633</Numerator>
              <Numerator>0.00113568</Numerator>
              <Numerator>0.00101653</Numerator>
              <Numerator>-0.000552402</Numerator>
              <Numerator>-0.000931762</Numerator>
              <Numerator>0.000129368</Numerator>
              <Numerator>0.000727343</Numerator>
              <Numerator>0.000125725</Numerator>
              <Numerator>-0.000488299</Numerator>
              <Numerator>-0.000237879</Numerator>
              <Numerator>0.000273009</Numerator>
              <Numerator>0.000248813</Numerator>
              <Numerator>-0.000112215</Numerator>
              <Numerator>-0.000202509</Numerator>
              <Numerator>1.27756e-05</Numerator>
              <Numerator>0.000136269</Numerator>
              <Numerator>3.35697e-05</Numerator>
              <Numerator>-7.44501e-05</Numerator>
              <Numerator>-4.39314e-05</Numerator>
              <Numerator>3.05109e-05</Numerator>
              <Numerator>3.42359e-05</Numerator>
              <Numerator>-5.71898e-06</Numerator>
              <Numerator>-2.37758e-05</Numerator>
              <Numerator>-1.0469e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">240.0</InputSampleRate>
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
        </Response>
      </Channel>
    </Station>
    <Station code="LLS">
      <Latitude unit="DEGREES">0.0</Latitude>
      <Longitude unit="DEGREES">0.0</Longitude>
      <Elevation unit="METERS">123456.0</Elevation>
      <Site>
        <Name/>
      </Site>
      <CreationDate>2026-12-17T14:37:17.042263Z</CreationDate>
      <Channel code="HHZ" startDate="2004-03-25T00:00:00.000000Z" locationCode="">
        <Latitude unit="DEGREES">0.0</Latitude>
        <Longitude unit="DEGREES">0.0</Longitude>
        <Elevation unit="METERS">123456.0</Elevation>
        <Depth unit="METERS">123456.0</Depth>
        <SampleRate>120.0</SampleRate>
        <Response>
          <InstrumentSensitivity>
            <Value>627615000.0</Value>
            <Frequency>1.0</Frequency>
            <InputUnits>
              <Name>M/S</Name>
              <Description>Velocity in Meters per Second</Description>
            </InputUnits>
            <OutputUnits>
              <Name>COUNTS</Name>
              <Description>Digital Counts</Description>
            </OutputUnits>
          </InstrumentSensitivity>
          <Stage number="1">
            <PolesZeros>
              <InputUnits>
                <Name>M/S</Name>
                <Description>Velocity in Meters per Second</Description>
              </InputUnits>
              <OutputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </OutputUnits>
              <PzTransferFunctionType>LAPLACE (RADIANS/SECOND)</PzTransferFunctionType>
              <NormalizationFactor>3.4684e+17</NormalizationFactor>
              <NormalizationFrequency unit="HERTZ">1.0</NormalizationFrequency>
              <Zero number="0">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="1">
                <Real minusError="0.0" plusError="0.0">0.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="2">
                <Real minusError="0.0" plusError="0.0">-15.15</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="3">
                <Real minusError="0.0" plusError="0.0">-176.6</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Zero>
              <Zero number="4">
                <Real minusError="0.0" plusError="0.0">-463.1</Real>
                <Imaginary minusError="0.0" plusError="0.0">-430.5</Imaginary>
              </Zero>
              <Zero number="5">
                <Real minusError="0.0" plusError="0.0">-463.1</Real>
                <Imaginary minusError="0.0" plusError="0.0">430.5</Imaginary>
              </Zero>
              <Pole number="0">
                <Real minusError="0.0" plusError="0.0">-0.037</Real>
                <Imaginary minusError="0.0" plusError="0.0">-0.037</Imaginary>
              </Pole>
              <Pole number="1">
                <Real minusError="0.0" plusError="0.0">-0.037</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.037</Imaginary>
              </Pole>
              <Pole number="2">
                <Real minusError="0.0" plusError="0.0">-15.64</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="3">
                <Real minusError="0.0" plusError="0.0">-97.34</Real>
                <Imaginary minusError="0.0" plusError="0.0">-400.7</Imaginary>
              </Pole>
              <Pole number="4">
                <Real minusError="0.0" plusError="0.0">-97.34</Real>
                <Imaginary minusError="0.0" plusError="0.0">400.7</Imaginary>
              </Pole>
              <Pole number="5">
                <Real minusError="0.0" plusError="0.0">-374.8</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="6">
                <Real minusError="0.0" plusError="0.0">-520.3</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="7">
                <Real minusError="0.0" plusError="0.0">-10530.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">-10050.0</Imaginary>
              </Pole>
              <Pole number="8">
                <Real minusError="0.0" plusError="0.0">-10530.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">10050.0</Imaginary>
              </Pole>
              <Pole number="9">
                <Real minusError="0.0" plusError="0.0">-13300.0</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
              <Pole number="10">
                <Real minusError="0.0" plusError="0.0">-255.097</Real>
                <Imaginary minusError="0.0" plusError="0.0">0.0</Imaginary>
              </Pole>
            </PolesZeros>
            <StageGain>
              <Value>1500.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="2">
            <Coefficients>
              <InputUnits>
                <Name>V</Name>
                <Description>Volts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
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
              <Value>418410.0</Value>
              <Frequency>1.0</Frequency>
            </StageGain>
          </Stage>
          <Stage number="3">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>3.78878e-05</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>3.78878e-05</Numerator>
            </Coefficients>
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
          <Stage number="4">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>3.78878e-05</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.18305</Numerator>
              <Numerator>0.158234</Numerator>
              <Numerator>0.115986</Numerator>
              <Numerator>0.0680539</Numerator>
              <Numerator>0.0260166</Numerator>
              <Numerator>-0.00263181</Numerator>
              <Numerator>-0.0161537</Numerator>
              <Numerator>-0.0176668</Numerator>
              <Numerator>-0.0126102</Numerator>
              <Numerator>-0.00607173</Numerator>
              <Numerator>-0.00115877</Numerator>
              <Numerator>0.00123444</Numerator>
              <Numerator>0.0016772</Numerator>
              <Numerator>0.00119834</Numerator>
              <Numerator>0.000591277</Numerator>
              <Numerator>0.000199727</Numerator>
              <Numerator>3.78878e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">6000.0</InputSampleRate>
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
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>1.27829e-05</Numerator>
              <Numerator>4.86436e-05</Numerator>
              <Numerator>0.000114412</Numerator>
              <Numerator>0.000191012</Numerator>
              <Numerator>0.000219187</Numerator>
              <Numerator>0.000104308</Numerator>
              <Numerator>-0.00024263</Numerator>
              <Numerator>-0.000828811</Numerator>
              <Numerator>-0.00149734</Numerator>
              <Numerator>-0.00189428</Numerator>
              <Numerator>-0.00154402</Numerator>
              <Numerator>-5.73342e-05</Numerator>
              <Numerator>0.00257422</Numerator>
              <Numerator>0.00572408</Numerator>
              <Numerator>0.00808691</Numerator>
              <Numerator>0.00798133</Numerator>
              <Numerator>0.00400912</Numerator>
              <Numerator>-0.00410132</Numerator>
              <Numerator>-0.0148003</Numerator>
              <Numerator>-0.0245514</Numerator>
              <Numerator>-0.0284513</Numerator>
              <Numerator>-0.0216121</Numerator>
              <Numerator>-0.000939619</Numerator>
              <Numerator>0.0333076</Numerator>
              <Numerator>0.0768324</Numerator>
              <Numerator>0.121895</Numerator>
              <Numerator>0.159156</Numerator>
              <Numerator>0.180251</Numerator>
              <Numerator>0.180251</Numerator>
              <Numerator>0.159156</Numerator>
              <Numerator>0.121895</Numerator>
              <Numerator>0.0768324</Numerator>
              <Numerator>0.0333076</Numerator>
              <Numerator>-0.000939619</Numerator>
              <Numerator>-0.0216121</Numerator>
              <Numerator>-0.0284513</Numerator>
              <Numerator>-0.0245514</Numerator>
              <Numerator>-0.0148003</Numerator>
              <Numerator>-0.00410132</Numerator>
              <Numerator>0.00400912</Numerator>
              <Numerator>0.00798133</Numerator>
              <Numerator>0.00808691</Numerator>
              <Numerator>0.00572408</Numerator>
              <Numerator>0.00257422</Numerator>
              <Numerator>-5.73342e-05</Numerator>
              <Numerator>-0.00154402</Numerator>
              <Numerator>-0.00189428</Numerator>
              <Numerator>-0.00149734</Numerator>
              <Numerator>-0.000828811</Numerator>
              <Numerator>-0.00024263</Numerator>
              <Numerator>0.000104308</Numerator>
              <Numerator>0.000219187</Numerator>
              <Numerator>0.000191012</Numerator>
              <Numerator>0.000114412</Numerator>
              <Numerator>4.86436e-05</Numerator>
              <Numerator>1.27829e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">1200.0</InputSampleRate>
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
          <Stage number="6">
            <Coefficients>
              <InputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </InputUnits>
              <OutputUnits>
                <Name>COUNTS</Name>
                <Description>Digital Counts</Description>
              </OutputUnits>
              <CfTransferFunctionType>DIGITAL</CfTransferFunctionType>
              <Numerator>-1.0469e-05</Numerator>
              <Numerator>-2.37758e-05</Numerator>
              <Numerator>-5.71898e-06</Numerator>
              <Numerator>3.42359e-05</Numerator>
              <Numerator>3.05109e-05</Numerator>
              <Numerator>-4.39314e-05</Numerator>
              <Numerator>-7.44501e-05</Numerator>
              <Numerator>3.35697e-05</Numerator>
              <Numerator>0.000136269</Numerator>
              <Numerator>1.27756e-05</Numerator>
              <Numerator>-0.000202509</Numerator>
              <Numerator>-0.000112215</Numerator>
              <Numerator>0.000248813</Numerator>
              <Numerator>0.000273009</Numerator>
              <Numerator>-0.000237879</Numerator>
              <Numerator>-0.000488299</Numerator>
              <Numerator>0.000125725</Numerator>
              <Numerator>0.000727343</Numerator>
              <Numerator>0.000129368</Numerator>
              <Numerator>-0.000931762</Numerator>
              <Numerator>-0.000552402</Numerator>
              <Numerator>0.00101653</Numerator>
              <Numerator>0.00113568</Numerator>
              <Numerator>-0.000879633</Numerator>
              <Numerator>-0.00182378</Numerator>
              <Numerator>0.000420099</Numerator>
              <Numerator>0.00250427</Numerator>
              <Numerator>0.000436356</Numerator>
              <Numerator>-0.00300832</Numerator>
              <Numerator>-0.00170771</Numerator>
              <Numerator>0.00312431</Numerator>
              <Numerator>0.00332718</Numerator>
              <Numerator>-0.00262574</Numerator>
              <Numerator>-0.00512246</Numerator>
              <Numerator>0.00131145</Numerator>
              <Numerator>0.00680853</Numerator>
              <Numerator>0.000946345</Numerator>
              <Numerator>-0.00799837</Numerator>
              <Numerator>-0.00415349</Numerator>
              <Numerator>0.00823239</Numerator>
              <Numerator>0.00815258</Numerator>
              <Numerator>-0.00702311</Numerator>
              <Numerator>-0.0125959</Numerator>
              <Numerator>0.003906</Numerator>
              <Numerator>0.0169353</Numerator>
              <Numerator>0.00151894</Numerator>
              <Numerator>-0.0204222</Numerator>
              <Numerator>-0.00957991</Numerator>
              <Numerator>0.0220943</Numerator>
              <Numerator>0.0206082</Numerator>
              <Numerator>-0.0206774</Numerator>
              <Numerator>-0.0352195</Numerator>
              <Numerator>0.0141705</Numerator>
              <Numerator>0.0552558</Numerator>
              <Numerator>0.00190459</Numerator>
              <Numerator>-0.087902</Numerator>
              <Numerator>-0.0450415</Numerator>
              <Numerator>0.182297</Numerator>
              <Numerator>0.410586</Numerator>
              <Numerator>0.410586</Numerator>
              <Numerator>0.182297</Numerator>
              <Numerator>-0.0450415</Numerator>
              <Numerator>-0.087902</Numerator>
              <Numerator>0.00190459</Numerator>
              <Numerator>0.0552558</Numerator>
              <Numerator>0.0141705</Numerator>
              <Numerator>-0.0352195</Numerator>
              <Numerator>-0.0206774</Numerator>
              <Numerator>0.0206082</Numerator>
              <Numerator>0.0220943</Numerator>
              <Numerator>-0.00957991</Numerator>
              <Numerator>-0.0204222</Numerator>
              <Numerator>0.00151894</Numerator>
              <Numerator>0.0169353</Numerator>
              <Numerator>0.003906</Numerator>
              <Numerator>-0.0125959</Numerator>
              <Numerator>-0.00702311</Numerator>
              <Numerator>0.00815258</Numerator>
              <Numerator>0.00823239</Numerator>
              <Numerator>-0.00415349</Numerator>
              <Numerator>-0.00799837</Numerator>
              <Numerator>0.000946345</Numerator>
              <Numerator>0.00680853</Numerator>
              <Numerator>0.00131145</Numerator>
              <Numerator>-0.00512246</Numerator>
              <Numerator>-0.00262574</Numerator>
              <Numerator>0.00332718</Numerator>
              <Numerator>0.00312431</Numerator>
              <Numerator>-0.00170771</Numerator>
              <Numerator>-0.00300832</Numerator>
              <Numerator>0.000436356</Numerator>
              <Numerator>0.00250427</Numerator>
              <Numerator>0.000420099</Numerator>
              <Numerator>-0.00182378</Numerator>
              <Numerator>-0.000879633</Numerator>
              <Numerator>0.00113568</Numerator>
              <Numerator>0.00101653</Numerator>
              <Numerator>-0.000552402</Numerator>
              <Numerator>-0.000931762</Numerator>
              <Numerator>0.000129368</Numerator>
              <Numerator>0.000727343</Numerator>
              <Numerator>0.000125725</Numerator>
              <Numerator>-0.000488299</Numerator>
              <Numerator>-0.000237879</Numerator>
              <Numerator>0.000273009</Numerator>
              <Numerator>0.000248813</Numerator>
              <Numerator>-0.000112215</Numerator>
              <Numerator>-0.000202509</Numerator>
              <Numerator>1.27756e-05</Numerator>
              <Numerator>0.000136269</Numerator>
              <Numerator>3.35697e-05</Numerator>
              <Numerator>-7.44501e-05</Numerator>
              <Numerator>-4.39314e-05</Numerator>
              <Numerator>3.05109e-05</Numerator>
              <Numerator>3.42359e-05</Numerator>
              <Numerator>-5.71898e-06</Numerator>
              <Numerator>-2.37758e-05</Numerator>
              <Numerator>-1.0469e-05</Numerator>
            </Coefficients>
            <Decimation>
              <InputSampleRate unit="HERTZ">240.0</InputSampleRate>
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
        </Response>
      </Channel>
    </Station>
  </Network>
</FDSNStationXML>
